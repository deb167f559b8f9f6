"""cffi (ABI mode) binding of libdiskimpact: the declarations below are the
public headers' structs (include/diskimpact/*.h) verbatim; at import their
sizes are checked against the loaded library (di_abi_sizeof), so a header
change that is not mirrored here fails loudly instead of corrupting memory."""
import ctypes.util
import os

from cffi import FFI

CDEF = r"""
enum di_status { DI_OK = 0, DI_EINVAL = 2, DI_ENUMERIC = 3, DI_ENOMEM = 4, DI_EIO = 5, DI_EINTR = 6, DI_ELIB = 7 };
struct di_error { int code; const char *file; int line; char msg[512]; };
void di_gsl_quiet(void);
const char *di_version(void);
const char *di_git_hash(void);
size_t di_abi_sizeof(const char *struct_name);

struct di_model;
struct di_scheme;
const struct di_model *di_model_find(const char *name);
const struct di_scheme *di_scheme_find(const char *name);
const char *di_scheme_names(void);

struct di_body {
  const struct di_model *model; size_t n; double mass; double radius; double c; double a0;
  double wall_v; double g; const void *wall;
};
enum di_spring_law { DI_SPRINGS_NONLINEAR = 0, DI_SPRINGS_LINEAR = 1 };
struct di_lattice_params { double radius; double theta; double a0; int wall; double kappa_disorder; uint64_t disorder_seed; int springs; };
struct di_modal_params { int nmax; double kmax; double sigma; double a0; int nquad; int blas; int parity; };
struct di_body_params { const struct di_model *model; struct di_lattice_params lattice; struct di_modal_params modal;
  union { double d; uint64_t u; void *ptr; unsigned char bytes[256]; } any; };
int di_body_create(const struct di_body_params *par, struct di_body **out, struct di_error *err);
int di_body_size(const struct di_body *b);
void di_body_free(struct di_body *b);
void di_body_params_default(struct di_body_params *bp, const struct di_model *model);

struct di_impact_opts {
  const struct di_scheme *scheme; double dt; double v; double temperature; int keep_drift;
  uint64_t seed, task; double gap_eps; double end_eps; double contact_frac; double energy_tol;
  int energy_every; double tmax;
  void *observe; void *observe_ctx; int observe_stride;
  void *finish; void *finish_ctx;
  void *cancel; void *cancel_ctx;
};
struct di_impact_result {
  double v_in; double v_out; double e; double contact_time; double t_end; double y_gap;
  double peak_force; double max_h; double energy_error; double e0; size_t steps; size_t force_evals;
  int defects; int defects_max; double elapsed_s;
  double vx_in, vx_out; double omega_in, omega_out; double L_in, L_out;
};
int di_impact_opts_model_default(struct di_impact_opts *o, const struct di_model *model,
                                 const char *integrator, struct di_error *err);
int di_impact_run(const struct di_body *b, const struct di_impact_opts *o,
                  struct di_impact_result *res, struct di_error *err);

struct di_record {
  int stride; size_t n; size_t cap;
  double *t, *y_com, *vy_com, *wall_force, *wall_energy, *h, *ymin;
  size_t nq; double *q_final; double *p_final; int have_final; int status; long step;
  double tu, lu, vu, fu, eu;
};
int di_record_create(const struct di_body *b, int stride, struct di_record **out, struct di_error *err);
void di_record_attach(struct di_record *rec, struct di_impact_opts *opts);
void di_record_free(struct di_record *rec);

struct di_sweep_spec {
  struct di_body_params body; struct di_impact_opts impact; const double *v; int nv;
  const double *theta; int ntheta; int samples; int threads;
};
struct di_sweep_row {
  int iv, itheta, sample; int status; int done; struct di_impact_result res; char msg[512];
};
int di_sweep_bodies(const struct di_sweep_spec *s, struct di_body ***bodies, struct di_error *err);
void di_sweep_bodies_free(const struct di_sweep_spec *s, struct di_body **bodies);
int di_sweep_run(const struct di_sweep_spec *s, struct di_body *const *bodies, struct di_sweep_row *rows,
                 void *progress, void *ctx, void *stop, struct di_error *err);

struct di_mode { int n; int l; int parity; double kR; double omega; double A, B; double C, S; };
struct di_mode_table { double sigma; int nmax; double kmax; int count; struct di_mode *mode; double min_gap; };
int di_modes_build(int nmax, double kmax, double sigma, int with_torsion, double dx,
                   struct di_mode_table **out, struct di_error *err);
void di_modes_free(struct di_mode_table *t);
double di_modal_cl(double sigma);

struct di_hertz { double radius; double young; double sigma; int constant; };
void di_hertz_default(struct di_hertz *hz);
double di_hertz_h(const struct di_hertz *hz, double F);
int di_hertz_force(const struct di_hertz *hz, double h, double *F, struct di_error *err);
double di_hertz_force_small(const struct di_hertz *hz, double h);
void di_hertz_max(const struct di_hertz *hz, double *F_max, double *h_max);
struct di_qs_opts { double A; double k; int end; double epsabs; double epsrel; double t_max; const struct di_hertz *law; };
struct di_qs_result { double e; double tau; double h_max; double t_hmax; size_t steps; };
void di_qs_default(struct di_qs_opts *o);
int di_qs2d_run(double v, const struct di_qs_opts *o, struct di_qs_result *r, struct di_error *err);
int di_qs2d_tau_quad(double v, double *tau, double *h_star, struct di_error *err);
double di_contact_time_law(double v);
double di_contact_time_fit(double v);

struct di_material { double youngs; double density; double poisson; double radius; double thickness; };
struct di_material_units { double c; double time; double length; double force; };
int di_material_units(const struct di_material *m, struct di_material_units *u, struct di_error *err);
struct di_table_spec {
  struct di_material mat; struct di_body_params body; struct di_impact_opts impact; const double *v; int nv;
  int orientations; int threads;
};
struct di_table_row {
  double v; double v_c; double e; double e_std; double contact_time; double peak_force; double max_compression;
  double energy_error; int resolved; int status;
};
struct di_table_fit {
  int n; int ok; double A, p; double A_c; double p_err; double rms_log; double max_rel; double v_min, v_max;
};
int di_table_run(const struct di_table_spec *s, struct di_table_row *rows, struct di_table_fit *fit,
                 struct di_error *err);
"""

_CHECKED = ["di_error", "di_body", "di_lattice_params", "di_modal_params", "di_body_params",
            "di_impact_opts", "di_impact_result", "di_sweep_spec", "di_sweep_row", "di_mode",
            "di_mode_table", "di_record", "di_hertz", "di_qs_opts", "di_qs_result", "di_material",
            "di_material_units", "di_table_spec", "di_table_row", "di_table_fit"]

ffi = FFI()
ffi.cdef(CDEF)


def _candidates():
    env = os.environ.get("DISKIMPACT_LIB")
    if env:
        yield env
        return
    here = os.path.dirname(os.path.abspath(__file__))
    try:  # written by the install rule: the library's path relative to this package
        from . import _config
        yield os.path.normpath(os.path.join(here, _config.LIBRARY))
    except ImportError:
        pass
    # a checkout: python/diskimpact -> build/libdiskimpact.so
    yield os.path.normpath(os.path.join(here, "..", "..", "build", "libdiskimpact.so"))
    found = ctypes.util.find_library("diskimpact")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(path)
            continue
        try:
            return ffi.dlopen(path), path
        except OSError as exc:
            tried.append(f"{path} ({exc})")
    raise ImportError("diskimpact: libdiskimpact.so not found; build it (make) or set DISKIMPACT_LIB "
                      "to its path. Tried: " + "; ".join(tried))


lib, LIBRARY_PATH = _load()
for _name in _CHECKED:
    _want = lib.di_abi_sizeof(_name.encode())
    _have = ffi.sizeof("struct " + _name)
    if _want != _have:
        raise ImportError(f"diskimpact: struct {_name} is {_want} bytes in {LIBRARY_PATH} but {_have} in "
                          "diskimpact/_ffi.py: the binding does not match this library's headers")
lib.di_gsl_quiet()
