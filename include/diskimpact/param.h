/* diskimpact/param.h — a model's parameters as a field table.
 *
 * Every model describes its parameter struct by a NULL-name terminated array
 * of struct di_param (name, type, offset into the struct, default, range,
 * unit, doc).  Everything that names or prints a model parameter is generated
 * from that table: the CLI options of every command that builds a body, the
 * --config keys, the --help text, the model keys of `impact --json` and the
 * sweep fingerprint.  A parameter's name is its CLI option (without "--") and
 * its --config key; library messages name the parameter ("radius: ..."), the
 * CLI adds the "--".
 *
 *   struct di_body_params bp;  di_body_params_default(&bp, di_model_find("modal"));
 *   di_body_params_set(&bp, "modes", "1189", &err);   // a preset: nmax = kmax = 50
 *   di_body_params_set(&bp, "sigma", "0.25", &err);
 */
#ifndef DISKIMPACT_PARAM_H
#define DISKIMPACT_PARAM_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "diskimpact/error.h"

enum di_param_type {
  DI_PARAM_DOUBLE = 0,  /* double, range [lo, hi] (lo excluded unless DI_PARAM_LO_INCL) */
  DI_PARAM_INT = 1,     /* int, whole number in [lo, hi] */
  DI_PARAM_U64 = 2,     /* uint64_t (a seed), any whole number from 0 to 2^64 - 1 */
  DI_PARAM_CHOICE = 3,  /* int: index of the name in choices[] */
  DI_PARAM_ANGLE = 4,   /* double stored in radians, given and printed in degrees in [lo, hi] */
  DI_PARAM_PRESET = 5   /* no storage: names in choices[], preset[i] = "name=value name=value" */
};

enum di_param_flags {
  DI_PARAM_LO_INCL = 1, /* lo itself is accepted */
  DI_PARAM_SHARED = 2,  /* set from a run option of the same name (seed): not a model option, never refused */
  DI_PARAM_CMD = 4,     /* its option is declared by the commands that take it (theta: one value, a list, ...) */
  DI_PARAM_HIDDEN = 8,  /* library only: no CLI option (still defaulted and fingerprinted) */
  DI_PARAM_SIZE = 16    /* sets the body's size (radius, nmax, kmax): named when a run is too large */
};

struct di_param {
  const char *name;     /* parameter name = CLI option without "--" = --config key */
  int type;             /* enum di_param_type */
  size_t offset;        /* offsetof() into the model's params struct (unused by presets) */
  const char *def;      /* default as the text the option takes ("20", "all", "0.33333333333333331") */
  double lo, hi;        /* accepted range (DOUBLE, INT, ANGLE in degrees) */
  int flags;            /* enum di_param_flags */
  const char *unit;     /* unit of the value: "d0", "1/R", "deg", "" */
  const char *metavar;  /* --help metavariable: "R", "all|rim" */
  const char *form;     /* the accepted form, for errors: "a radius in d0 from 2 to 2000" */
  const char *doc;      /* one line for --help */
  const char *const *choices;   /* CHOICE, PRESET: NULL-terminated names */
  const char *const *preset;    /* PRESET: per choice, the assignments it stands for */
  const char *json;     /* key in `impact --json` (NULL: not printed there) */
};

/* The entry called name, or NULL. */
const struct di_param *di_param_find(const struct di_param *table, const char *name);
/* Every field of p set to its default (presets are skipped). */
void di_params_default(const struct di_param *table, void *p);
/* Set parameter `name` of p from text. DI_EINVAL with one line naming the
 * parameter, the value and the accepted form, e.g.
 *   "radius: '1.9' is not accepted; expected a radius in d0 from 2 to 2000". */
int di_param_set(const struct di_param *table, void *p, const char *name, const char *value, struct di_error *err);
/* The value of a DOUBLE, ANGLE (radians) or INT field as a double. */
double di_param_value(const struct di_param *par, const void *p);
/* The value of one field as text (what the option would take; CSV-safe). */
int di_param_format(const struct di_param *par, const void *p, char *buf, size_t n);
/* `"json": value, ` for every entry with a json key, in table order. */
void di_params_json(FILE *fp, const struct di_param *table, const void *p);
/* "radius 20 d0, theta 0 deg, wall all, ...": every stored field (not the
 * hidden ones) as text for output headers. */
void di_params_text(FILE *fp, const struct di_param *table, const void *p);
/* FNV-1a of every stored field (name and exact value) folded into h. */
uint64_t di_params_hash(const struct di_param *table, const void *p, uint64_t h);
/* Number of entries. */
int di_params_count(const struct di_param *table);

#endif
