"""The scene builder and the ``axisph`` command: a deck any scene writes runs, conserves
energy and mass, and sums up what the dump holds; the VTU export holds the dump's values."""

from __future__ import annotations

import json
import re
from pathlib import Path

import axisph.scene
import numpy as np
import pytest
from axisph import materials
from axisph.cli import main
from axisph.dump import read_dump
from axisph.scene import Particle, Plate, Scene, Wall

# a 10 um Cu particle at 600 m/s on a 5 um Al plate, 10 particles across: about 1000 atoms
CU_ON_AL = Scene(Particle("Cu", diameter=10e-6, velocity=600.0), Plate("6061", thickness=5e-6),
                 dx=1e-6, time=4e-9)


def test_deck_only_writes_a_wall_based_plate(tmp_path: Path, capsys) -> None:
    out = tmp_path / "cu"
    code = main(["impact", "--particle", "Cu", "--substrate", "6061", "--diameter", "10e-6",
                 "--velocity", "600", "--dx", "1e-6", "--time", "4e-9",
                 "--plate-thickness", "5e-6", "--out", str(out),
                 "--deck-only"])
    assert code == 0
    deck = (out / "in.scene").read_text()
    assert deck == CU_ON_AL.deck()
    assert "axisph/wall ylo" in deck and "setforce" not in deck
    assert "wrote" in capsys.readouterr().out


def test_deck_defaults_to_the_tensile_cutoff_and_removal(tmp_path: Path) -> None:
    deck = CU_ON_AL.deck()
    coeffs = [line for line in deck.splitlines() if line.startswith("pair_coeff  ")]
    own = [line for line in coeffs if line.split()[1] == line.split()[2]]
    assert len(own) == 2 and all(line.endswith(" pmin -2000000000.0 0.1") for line in own)
    assert "outside remove" in deck and "lost ignore" in deck
    plain = Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9, tension="none",
                  outside="stop").deck()
    assert " pmin " not in plain and "outside stop" in plain and "lost ignore" not in plain
    out = tmp_path / "plain"
    assert main(["impact", "--particle", "Cu", "--substrate", "6061", "--diameter", "10e-6",
                 "--velocity", "600", "--dx", "1e-6", "--time", "4e-9",
                 "--plate-thickness", "5e-6", "--tension", "none",
                 "--outside", "stop", "--out", str(out), "--deck-only"]) == 0
    assert (out / "in.scene").read_text() == plain
    with pytest.raises(ValueError, match="tension"):
        Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9, tension="spall")
    with pytest.raises(ValueError, match="pmin"):
        Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9, pmin=1e9)
    assert "pair_coeff  1 2 contact stiffness 1.0\n" in deck
    stiff = Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9,
                  contact_stiffness=2.0).deck()
    assert "pair_coeff  1 2 contact stiffness 2.0\n" in stiff
    assert main(["impact", "--particle", "Cu", "--substrate", "6061", "--diameter", "10e-6",
                 "--velocity", "600", "--dx", "1e-6", "--time", "4e-9",
                 "--plate-thickness", "5e-6", "--contact-stiffness",
                 "2", "--out", str(tmp_path / "stiff"), "--deck-only"]) == 0
    assert (tmp_path / "stiff" / "in.scene").read_text() == stiff
    with pytest.raises(ValueError, match="stiffness"):
        Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9, contact_stiffness=0.0)
    damped = Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9,
                   contact_damping=0.1).deck()
    assert "pair_coeff  1 2 contact stiffness 1.0 damping 0.1\n" in damped
    assert main(["impact", "--particle", "Cu", "--substrate", "6061", "--diameter", "10e-6",
                 "--velocity", "600", "--dx", "1e-6", "--time", "4e-9",
                 "--plate-thickness", "5e-6", "--contact-damping", "0.1",
                 "--out", str(tmp_path / "damped"), "--deck-only"]) == 0
    assert (tmp_path / "damped" / "in.scene").read_text() == damped
    for bad in (-0.1, 0.6, float("nan")):
        with pytest.raises(ValueError, match="damping"):
            Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=1e-6, time=4e-9, contact_damping=bad)
    # on a rigid wall the wall is damped; under a plate the base is not
    on_wall = Scene(CU_ON_AL.particle, Wall(), dx=1e-6, time=4e-9, contact_damping=0.1).deck()
    assert re.search(r"^fix +base all axisph/wall ylo \S+ damping 0.1$",
                     on_wall, re.MULTILINE)
    assert re.search(r"^fix +base all axisph/wall ylo \S+$", damped, re.MULTILINE)


def test_unknown_material_is_named(tmp_path: Path, capsys) -> None:
    code = main(["impact", "--particle", "Unobtainium", "--substrate", "wall", "--diameter",
                 "1e-5", "--velocity", "100", "--cells", "10", "--time", "1e-9", "--out",
                 str(tmp_path / "x"), "--deck-only"])
    assert code == 2
    assert "Unobtainium" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize(("flags", "message"), [
    (["--dx", "0"], "dx must be > 0, got 0.0"),
    (["--dx", "5e-6"], "gives 2 particles across the 1e-05 m particle; at least 4"),
    (["--cells", "0"], "--cells must be at least 1, got 0"),
    (["--cells", "2"], "gives 2 particles across"),
    (["--dx", "1e-6", "--time", "0"], "time after contact must be > 0, got 0.0"),
    (["--dx", "1e-6", "--time=-1e-9"], "time after contact must be > 0"),
    (["--dx", "1e-6", "--dump-every", "0"], "dump interval must be > 0, got 0.0"),
    (["--dx", "1e-6", "--plate-thickness", "0"], "plate thickness must be > 0, got 0.0"),
    (["--dx", "1e-6", "--plate-radius=-1e-6"], "plate radius must be > 0"),
    (["--dx", "1e-6", "--particle-temperature", "5000"],
     "particle temperature 5000 K is at or above the melting point of OFHC-Cu, 1356 K"),
    (["--dx", "1e-6", "--substrate-temperature", "inf"], "plate temperature must be > 0"),
    (["--dx", "1e-6", "--velocity", "nan"], "diameter, velocity and temperature must be > 0"),
    (["--dx", "1e-6", "--np", "0"], "--np must be at least 1, got 0"),
    (["--dx", "1e-6", "--contact-damping", "0.6"],
     "the contact damping must be in [0, 0.5], got 0.6"),
])
def test_bad_scene_input_is_named(tmp_path: Path, capsys, flags: list[str],
                                  message: str) -> None:
    # each bad value stops the command before it writes anything, with a message that
    # names it (no traceback)
    args = ["impact", "--particle", "Cu", "--substrate", "6061", "--diameter", "10e-6",
            "--velocity", "600", "--time", "4e-9", "--out", str(tmp_path / "x")]
    # a later flag of argparse overrides an earlier one
    code = main(args + flags)
    err = capsys.readouterr().err
    assert code == 2, err
    assert message in err
    assert not (tmp_path / "x").exists()


def test_scene_run_conserves_and_sums_up(tmp_path: Path) -> None:
    result = CU_ON_AL.run(tmp_path / "cu", nprocs=1)
    assert result.returncode == 0, result.output[-2000:]
    summary = json.loads((tmp_path / "cu" / "summary.json").read_text())
    assert summary == result.summary
    assert summary["stop_reason"] == ""
    assert summary["reached_time"] == pytest.approx(4e-9, rel=0.05)
    # the energy of the two bodies, the wall doing no work on a resting plate
    assert abs(summary["energy_error"]) < 0.01
    last = result.frames[-1]
    counts = summary["particles"]
    assert np.count_nonzero(last["type"] == 1) == counts["particle"]
    assert np.count_nonzero(last["type"] == 2) == counts["target"]
    keys = summary["key_numbers"]
    assert keys["time_s"] == pytest.approx(last.time)
    # the particle flattens, heats and yields; the plate's far corner, which no heat has
    # reached in 4 ns (diffusion length 0.5 um) and which yields only a little, heats by a
    # small fraction of that
    assert keys["particle_height_m"] < 0.95 * 10e-6
    assert keys["particle_radius_max_m"] > 0.5 * 10e-6
    assert keys["particle_T_max_K"] > 293.15 + 20.0
    assert keys["particle_epsp_max"] > 0.1
    # the contact on the axis is in compression, and the number is the mean of the
    # particle's lowest axis particles of the last frame
    assert keys["interface_sig_zz_axis_Pa"] < 0.0
    column = (last["type"] == 1) & (last["x"] < 1.5 * CU_ON_AL.dx)
    bottom = column & (last["y"] < last["y"][column].min() + 2.0 * CU_ON_AL.dx)
    assert keys["interface_sig_zz_axis_Pa"] == pytest.approx(float(last["sig_zz"][bottom].mean()))
    plate = last["type"] == 2
    corner = np.argmax(np.where(plate, last["x"] - last["y"], -np.inf))
    assert last["d_temp"][corner] - 293.15 < 0.02 * (keys["particle_T_max_K"] - 293.15)
    # the key numbers are those of the last frame
    part = last["type"] == 1
    assert keys["particle_T_max_K"] == pytest.approx(float(last["d_temp"][part].max()))
    # but the depth, the deepest the particle's lowest atom got below the plate's top over
    # the frames: the Cu particle goes into the softer Al, by more than half a spacing and
    # by less than its radius in 4 ns
    first = result.frames[0]
    top = first["y"][first["type"] == 2].max()
    deepest = max(top - f["y"][f["type"] == 1].min() for f in result.frames)
    assert keys["penetration_depth_m"] == pytest.approx(float(deepest))
    assert 0.5 * CU_ON_AL.dx < keys["penetration_depth_m"] < 5e-6


def test_the_default_plate_is_thicker_under_a_denser_particle() -> None:
    # the paper's plate (half a diameter) under Al on Ti, two diameters under W on Ti and
    # Cu on the paper's Al; an explicit thickness wins
    def thickness(particle: str, plate: Plate) -> float:
        return Scene(Particle(particle, diameter=10e-6, velocity=600.0), plate, dx=0.5e-6,
                     time=1e-9).plate_size()[1]

    assert thickness("Al", Plate("Ti")) == pytest.approx(5e-6)
    assert thickness("W", Plate("Ti")) == pytest.approx(20e-6)
    assert thickness("Cu", Plate("Al")) == pytest.approx(20e-6)
    assert thickness("W", Plate("Ti", thickness=5e-6)) == pytest.approx(5e-6)


def test_a_particle_through_its_plate_is_flagged(tmp_path: Path) -> None:
    # a W particle at 700 m/s goes through a Ti plate half its diameter thick (it reaches
    # the rigid base within 15 ns); on a plate twice its diameter it stays far above it
    particle = Particle("W", diameter=10e-6, velocity=700.0)
    thin = Scene(particle, Plate("Ti", thickness=5e-6), dx=1e-6, time=20e-9).run(
        tmp_path / "thin")
    assert thin.returncode == 0, thin.output[-2000:]
    assert len(thin.summary["warnings"]) == 1
    assert "gone through the plate" in thin.summary["warnings"][0]
    lowest = min(float(f["y"][f["type"] == 1].min()) for f in thin.frames)
    assert lowest + 5e-6 < 4.0 * 1e-6
    thick = Scene(particle, Plate("Ti", thickness=20e-6), dx=1e-6, time=20e-9).run(
        tmp_path / "thick")
    assert thick.returncode == 0, thick.output[-2000:]
    assert thick.summary["warnings"] == []
    assert min(float(f["y"][f["type"] == 1].min()) for f in thick.frames) > -10e-6


def test_vtu_export_holds_the_dump(tmp_path: Path) -> None:
    meshio = pytest.importorskip("meshio")
    scene = Scene(Particle("Al", diameter=10e-6, velocity=100.0), Wall(), dx=1e-6, time=1e-9,
                  conduction=False)
    result = scene.run(tmp_path / "al", nprocs=1)
    assert result.returncode == 0, result.output[-2000:]
    assert main(["export", str(tmp_path / "al")]) == 0
    pvd = (tmp_path / "al" / "vtu" / "scene.pvd").read_text()
    frames = read_dump(tmp_path / "al" / "scene.dump")
    files = sorted((tmp_path / "al" / "vtu").glob("scene_*.vtu"))
    assert len(files) == len(frames) and pvd.count("<DataSet") == len(frames)
    mesh = meshio.read(files[-1])
    last = frames[-1]
    assert mesh.points.shape[0] == len(last["id"])
    assert np.allclose(mesh.points[:, 0], last["x"]) and np.allclose(mesh.points[:, 1],
                                                                     last["y"])
    assert np.allclose(mesh.point_data["d_temp"], last["d_temp"])
    # no target particles: the wall is a plane
    assert np.all(last["type"] == 1)


def test_error_stop_is_reported_with_its_drift(tmp_path: Path) -> None:
    # a watchdog tolerance below the contact's own energy error at this coarse spacing (0.6 %
    # over the run, 0.26 % at 2.5 ns) stops the contact run: the summary names the error,
    # the time it stopped at, and the drift of the last thermo row before it
    scene = Scene(Particle("Cu", diameter=10e-6, velocity=600.0), Plate("6061"), dx=1e-6,
                  time=4e-9, fix_keywords="energy 5e-3")
    result = scene.run(tmp_path / "cu", nprocs=1)
    assert result.returncode != 0
    summary = result.summary
    assert "energy" in summary["stop_reason"] and "ERROR" in summary["stop_reason"]
    assert 0.0 < summary["reached_time"] < 4e-9
    assert summary["reached_time"] > float(result.thermo["Time"][-1])
    assert summary["energy_error"] == pytest.approx(float(result.thermo["f_sph[15]"][-1]))


def test_materials_library_is_consistent() -> None:
    # every library material has a positive density, moduli and melting point, and its
    # sound speed from them is that of a metal
    for name in materials.names():
        m = materials.load(name)
        assert m.rho0 > 0.0 and m.bulk_modulus > 0.0 and m.shear_modulus > 0.0
        assert m.melting_temperature > 300.0
        c = np.sqrt((m.bulk_modulus + 4.0 * m.shear_modulus / 3.0) / m.rho0)
        assert 2000.0 < c < 8000.0, name


def test_a_large_scene_splits_the_ranks_before_it_makes_its_atoms(tmp_path: Path,
                                                                  monkeypatch) -> None:
    """Above scene.COARSE_SPLIT_ATOMS particles the deck balances the ranks on a coarse copy
    of the bodies before it creates them (each rank then allocates for its share only);
    the atoms it makes and their start are those of the plain deck."""
    short = Scene(CU_ON_AL.particle, CU_ON_AL.target, dx=0.5e-6, time=0.2e-9)
    plain = short.run(tmp_path / "plain", nprocs=2)
    assert "balance     1.0 rcb\ndelete_atoms" not in short.deck()
    monkeypatch.setattr(axisph.scene, "COARSE_SPLIT_ATOMS", 0)
    deck = short.deck()
    assert deck.index("delete_atoms group all") < deck.index("create_atoms 1 region particle\n"
                                                              "create_atoms 2 region plate\n"
                                                              "group")
    split = short.run(tmp_path / "split", nprocs=2)
    for result in (plain, split):
        assert result.returncode == 0 and result.summary["stop_reason"] == "", \
            result.output[-2000:]
    assert split.summary["particles"] == plain.summary["particles"]
    a, b = plain.frames[0], split.frames[0]
    ia, ib = np.lexsort((a["y"], a["x"])), np.lexsort((b["y"], b["x"]))
    for column in ("x", "y", "vy", "d_temp", "d_rho"):
        assert np.array_equal(a[column][ia], b[column][ib]), column
    assert split.summary["kinetic_energy_at_contact"] == pytest.approx(
        plain.summary["kinetic_energy_at_contact"], rel=1e-12)
