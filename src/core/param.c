/* Generic parameter tables (diskimpact/param.h). */
#include "diskimpact/param.h"

#include <inttypes.h>
#include <math.h>
#include <string.h>

#include "diskimpact/io.h"
#include "diskimpact/table.h"

const struct di_param *di_param_find(const struct di_param *t, const char *name)
{
  for (; t && t->name; t++)
    if (strcmp(t->name, name) == 0) return t;
  return NULL;
}

int di_params_count(const struct di_param *t)
{
  int n = 0;
  while (t && t[n].name) n++;
  return n;
}

static int choice_index(const struct di_param *d, const char *value)
{
  for (int i = 0; d->choices && d->choices[i]; i++)
    if (strcmp(d->choices[i], value) == 0) return i;
  return -1;
}

static int bad(const struct di_param *d, const char *value, struct di_error *err)
{
  if (d->form)
    return DI_FAIL(err, DI_EINVAL, "%s: '%s' is not accepted; expected %s", d->name, value, d->form);
  if (d->type == DI_PARAM_INT)
    return DI_FAIL(err, DI_EINVAL, "%s: '%s' is not accepted; expected a whole number from %.0f to %.0f", d->name, value,
                   d->lo, d->hi);
  if (d->type == DI_PARAM_U64)
    return DI_FAIL(err, DI_EINVAL, "%s: '%s' is not accepted; expected a whole number from 0 to 18446744073709551615",
                   d->name, value);
  return DI_FAIL(err, DI_EINVAL, "%s: '%s' is not accepted; expected %s", d->name, value, d->metavar ? d->metavar : "a value");
}

static int in_range(const struct di_param *d, double v)
{
  return ((d->flags & DI_PARAM_LO_INCL) ? v >= d->lo : v > d->lo) && v <= d->hi;
}

/* A preset: every "name=value" of its assignment list, in order. */
static int set_preset(const struct di_param *t, void *p, const struct di_param *d, const char *value, struct di_error *err)
{
  int k = choice_index(d, value);
  if (k < 0) return bad(d, value, err);
  const char *s = d->preset[k];
  while (*s) {
    char name[64], val[64];
    size_t ln = strcspn(s, "="), lv;
    if (ln >= sizeof name || s[ln] != '=') return DI_FAIL(err, DI_EINVAL, "%s: malformed preset '%s'", d->name, d->preset[k]);
    memcpy(name, s, ln);
    name[ln] = '\0';
    s += ln + 1;
    lv = strcspn(s, " ");
    if (lv >= sizeof val) return DI_FAIL(err, DI_EINVAL, "%s: malformed preset '%s'", d->name, d->preset[k]);
    memcpy(val, s, lv);
    val[lv] = '\0';
    s += lv;
    while (*s == ' ') s++;
    int rc = di_param_set(t, p, name, val, err);
    if (rc) return rc;
  }
  return DI_OK;
}

int di_param_set(const struct di_param *t, void *p, const char *name, const char *value, struct di_error *err)
{
  const struct di_param *d = di_param_find(t, name);
  if (!d) return DI_FAIL(err, DI_EINVAL, "%s: no such parameter", name);
  char *at = (char *)p + d->offset;
  double x;
  long l;
  uint64_t u;
  switch (d->type) {
  case DI_PARAM_DOUBLE:
  case DI_PARAM_ANGLE:
    if (di_parse_double(value, &x) || !in_range(d, x)) return bad(d, value, err);
    if (d->type == DI_PARAM_ANGLE) x = x * M_PI / 180.0;
    memcpy(at, &x, sizeof x);
    return DI_OK;
  case DI_PARAM_INT:
    if (di_parse_long(value, (long)d->lo, (long)d->hi, &l)) return bad(d, value, err);
    *(int *)(void *)at = (int)l;
    return DI_OK;
  case DI_PARAM_U64:
    if (di_parse_u64(value, &u)) return bad(d, value, err);
    memcpy(at, &u, sizeof u);
    return DI_OK;
  case DI_PARAM_CHOICE:
    l = choice_index(d, value);
    if (l < 0) return bad(d, value, err);
    *(int *)(void *)at = (int)l;
    return DI_OK;
  case DI_PARAM_PRESET:
    return set_preset(t, p, d, value, err);
  }
  return DI_FAIL(err, DI_EINVAL, "%s: unknown parameter type %d", name, d->type);
}

void di_params_default(const struct di_param *t, void *p)
{
  struct di_error err = { 0 };
  for (const struct di_param *d = t; d && d->name; d++)
    if (d->type != DI_PARAM_PRESET && d->def) di_param_set(t, p, d->name, d->def, &err);
}

double di_param_value(const struct di_param *d, const void *p)
{
  const char *at = (const char *)p + d->offset;
  double x;
  if (d->type == DI_PARAM_INT || d->type == DI_PARAM_CHOICE) return *(const int *)(const void *)at;
  if (d->type != DI_PARAM_DOUBLE && d->type != DI_PARAM_ANGLE) return NAN;
  memcpy(&x, at, sizeof x);
  return x;
}

int di_param_format(const struct di_param *d, const void *p, char *buf, size_t n)
{
  const char *at = (const char *)p + d->offset;
  double x;
  uint64_t u;
  int k;
  switch (d->type) {
  case DI_PARAM_DOUBLE:
    memcpy(&x, at, sizeof x);
    return snprintf(buf, n, "%.17g", x);
  case DI_PARAM_ANGLE:
    memcpy(&x, at, sizeof x);
    return snprintf(buf, n, "%.17g", di_theta_deg(x));
  case DI_PARAM_INT:
    return snprintf(buf, n, "%d", *(const int *)(const void *)at);
  case DI_PARAM_U64:
    memcpy(&u, at, sizeof u);
    return snprintf(buf, n, "%" PRIu64, u);
  case DI_PARAM_CHOICE:
    k = *(const int *)(const void *)at;
    for (int i = 0; d->choices && d->choices[i]; i++)
      if (i == k) return snprintf(buf, n, "%s", d->choices[i]);
    return snprintf(buf, n, "%d", k);
  }
  return snprintf(buf, n, "%s", "");
}

void di_params_json(FILE *fp, const struct di_param *t, const void *p)
{
  for (const struct di_param *d = t; d && d->name; d++) {
    if (!d->json || d->type == DI_PARAM_PRESET) continue;
    const char *at = (const char *)p + d->offset;
    double x;
    char buf[64];
    switch (d->type) {
    case DI_PARAM_DOUBLE:
    case DI_PARAM_ANGLE:
      memcpy(&x, at, sizeof x);
      di_jprintf(fp, "\"%s\": %.17g, ", d->json, d->type == DI_PARAM_ANGLE ? di_theta_deg(x) : x);
      break;
    case DI_PARAM_CHOICE:
      di_param_format(d, p, buf, sizeof buf);
      di_jprintf(fp, "\"%s\": \"%s\", ", d->json, buf);
      break;
    default:
      di_param_format(d, p, buf, sizeof buf);
      di_jprintf(fp, "\"%s\": %s, ", d->json, buf);
    }
  }
}

void di_params_text(FILE *fp, const struct di_param *t, const void *p)
{
  int k = 0;
  for (const struct di_param *d = t; d && d->name; d++) {
    if (d->type == DI_PARAM_PRESET || (d->flags & DI_PARAM_HIDDEN)) continue;
    char buf[64];
    di_param_format(d, p, buf, sizeof buf);
    di_tprintf(fp, "%s%s %s%s%s", k++ ? ", " : "", d->name, buf, d->unit && *d->unit ? " " : "", d->unit ? d->unit : "");
  }
}

static uint64_t fnv(uint64_t h, const char *s)
{
  for (; *s; s++) {
    h ^= (unsigned char)*s;
    h *= 1099511628211ull;
  }
  return h;
}

uint64_t di_params_hash(const struct di_param *t, const void *p, uint64_t h)
{
  for (const struct di_param *d = t; d && d->name; d++) {
    if (d->type == DI_PARAM_PRESET) continue;
    const char *at = (const char *)p + d->offset;
    char buf[96];
    if (d->type == DI_PARAM_DOUBLE || d->type == DI_PARAM_ANGLE) {
      double x;
      memcpy(&x, at, sizeof x);
      snprintf(buf, sizeof buf, "%s %a|", d->name, x);   /* exact: hex float */
    } else {
      char v[64];
      di_param_format(d, p, v, sizeof v);
      snprintf(buf, sizeof buf, "%s %s|", d->name, v);
    }
    h = fnv(h, buf);
  }
  return h;
}
