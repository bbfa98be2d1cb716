/* -*- c++ -*- ----------------------------------------------------------
   axisph - axisymmetric SPH for LAMMPS
------------------------------------------------------------------------- */

// Registration record of the LAMMPS plugin interface (src/PLUGIN).  The
// wheel does not ship lammpsplugin.h, so the layout is declared here; it is
// the plain C struct LAMMPS passes to its registration callback.

#ifndef AXISPH_PLUGIN_API_H
#define AXISPH_PLUGIN_API_H

extern "C" {

typedef void *(lammpsplugin_factory1) (void *);
typedef void *(lammpsplugin_factory2) (void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);

void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
const char *axisph_lammps_version();
const char *axisph_version();
}

#endif
