/* Sweep journal (diskimpact/sweep.h): crash-safe record of finished tasks.
 *
 * Format (text, one line per record):
 *   header: "# diskimpact-journal 1 fingerprint <16 hex> tasks <n>"
 *   record: "T <k> <status> <iv> <itheta> <sample> <14 result fields> <msg hex> <fnv 16 hex>"
 * Doubles are written as C99 hex floats (%a), so a resumed table is bitwise
 * identical to an uninterrupted one. Each record is flushed and fsync'd; a
 * record torn by a kill (no newline, or a bad checksum) is cut off on resume
 * and its task is run again. */
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "diskimpact/sweep.h"

struct di_journal {
  FILE *fp;
  char *path;
  int ntasks;
};

static uint64_t fnv1a(const char *p, size_t n)
{
  uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)p[i];
    h *= 1099511628211ull;
  }
  return h;
}

#define NRES 14

static void res_to_array(const struct di_impact_result *r, double *a)
{
  a[0] = r->v_in; a[1] = r->v_out; a[2] = r->e; a[3] = r->contact_time; a[4] = r->t_end;
  a[5] = r->y_gap; a[6] = r->peak_force; a[7] = r->max_h; a[8] = r->energy_error; a[9] = r->e0;
  a[10] = (double)r->steps; a[11] = (double)r->force_evals; a[12] = r->defects; a[13] = r->defects_max;
}

static void array_to_res(const double *a, struct di_impact_result *r)
{
  memset(r, 0, sizeof *r);
  r->v_in = a[0]; r->v_out = a[1]; r->e = a[2]; r->contact_time = a[3]; r->t_end = a[4];
  r->y_gap = a[5]; r->peak_force = a[6]; r->max_h = a[7]; r->energy_error = a[8]; r->e0 = a[9];
  r->steps = (size_t)a[10]; r->force_evals = (size_t)a[11]; r->defects = (int)a[12]; r->defects_max = (int)a[13];
}

/* Parse one record line (without the newline). 0 on success. */
static int parse_record(char *line, int ntasks, int *k, struct di_sweep_row *row)
{
  size_t len = strlen(line);
  char *sp = strrchr(line, ' ');
  if (!sp || line[0] != 'T' || line[1] != ' ') return -1;
  char *end;
  uint64_t ck = strtoull(sp + 1, &end, 16);
  if (*end != '\0' || end - (sp + 1) != 16) return -1;
  if (fnv1a(line, (size_t)(sp - line)) != ck) return -1;
  (void)len;
  *sp = '\0';
  char *save = NULL, *tok = strtok_r(line + 2, " ", &save);
  long iv[5];
  for (int i = 0; i < 5; i++) {
    if (!tok) return -1;
    iv[i] = strtol(tok, &end, 10);
    if (*end) return -1;
    tok = strtok_r(NULL, " ", &save);
  }
  double a[NRES];
  for (int i = 0; i < NRES; i++) {
    if (!tok) return -1;
    a[i] = strtod(tok, &end);
    if (*end) return -1;
    tok = strtok_r(NULL, " ", &save);
  }
  if (!tok || strtok_r(NULL, " ", &save)) return -1;
  if (iv[0] < 0 || iv[0] >= ntasks) return -1;
  memset(row, 0, sizeof *row);
  *k = (int)iv[0];
  row->status = (int)iv[1];
  row->iv = (int)iv[2];
  row->itheta = (int)iv[3];
  row->sample = (int)iv[4];
  array_to_res(a, &row->res);
  size_t hl = strlen(tok);
  if (hl % 2 || hl / 2 >= sizeof row->msg || (hl == 1 && tok[0] == '-')) return -1;
  if (strcmp(tok, "-") != 0)
    for (size_t i = 0; i < hl / 2; i++) {
      unsigned v;
      if (sscanf(tok + 2 * i, "%2x", &v) != 1) return -1;
      row->msg[i] = (char)v;
    }
  row->done = 1;
  return 0;
}

int di_journal_open(const char *path, const struct di_sweep_spec *s, struct di_sweep_row *rows,
                    struct di_journal **out, int *resumed, struct di_error *err)
{
  *out = NULL;
  *resumed = 0;
  const int nt = di_sweep_ntasks(s);
  char header[128];
  snprintf(header, sizeof header, "# diskimpact-journal 1 fingerprint %016" PRIx64 " tasks %d", di_sweep_fingerprint(s), nt);
  FILE *fp = fopen(path, "r+");
  long keep = 0;
  if (!fp && errno == ENOENT) {
    fp = fopen(path, "w+");
    if (!fp) return DI_FAIL(err, DI_EIO, "--journal: cannot create '%s': %s", path, strerror(errno));
    fprintf(fp, "%s\n", header);
    if (fflush(fp) || fsync(fileno(fp))) {
      fclose(fp);
      return DI_FAIL(err, DI_EIO, "--journal: cannot write '%s': %s", path, strerror(errno));
    }
    keep = ftell(fp);
  } else if (!fp) {
    return DI_FAIL(err, DI_EIO, "--journal: cannot open '%s': %s", path, strerror(errno));
  } else {
    char *line = NULL;
    size_t cap = 0;
    ssize_t n = getline(&line, &cap, fp);
    if (n <= 0 || line[n - 1] != '\n' || (line[n - 1] = '\0', strcmp(line, header) != 0)) {
      int empty = n <= 0;
      free(line);
      fclose(fp);
      if (empty) return DI_FAIL(err, DI_EINVAL, "--journal: '%s' is empty or not a diskimpact journal; remove it or name another file", path);
      return DI_FAIL(err, DI_EINVAL, "--journal: '%s' belongs to a different sweep (parameters, speeds, seed or version differ); remove it or name another file", path);
    }
    keep = ftell(fp);
    while ((n = getline(&line, &cap, fp)) > 0) {
      if (line[n - 1] != '\n') break;            /* torn last record */
      line[n - 1] = '\0';
      int k;
      struct di_sweep_row r;
      if (parse_record(line, nt, &k, &r) != 0) break;  /* corrupt from here on */
      if (!rows[k].done) {
        rows[k] = r;
        (*resumed)++;
      }
      keep = ftell(fp);
    }
    free(line);
    if (ftruncate(fileno(fp), keep) != 0 || fseek(fp, keep, SEEK_SET) != 0) {
      fclose(fp);
      return DI_FAIL(err, DI_EIO, "--journal: cannot repair '%s': %s", path, strerror(errno));
    }
  }
  struct di_journal *j = calloc(1, sizeof *j);
  if (!j || !(j->path = strdup(path))) {
    free(j);
    fclose(fp);
    return DI_FAIL(err, DI_ENOMEM, "out of memory");
  }
  j->fp = fp;
  j->ntasks = nt;
  *out = j;
  return DI_OK;
}

int di_journal_append(struct di_journal *j, int k, const struct di_sweep_row *row, struct di_error *err)
{
  char buf[2048];
  double a[NRES];
  res_to_array(&row->res, a);
  int n = snprintf(buf, sizeof buf, "T %d %d %d %d %d", k, row->status, row->iv, row->itheta, row->sample);
  for (int i = 0; i < NRES; i++) n += snprintf(buf + n, sizeof buf - n, " %a", a[i]);
  n += snprintf(buf + n, sizeof buf - n, " ");
  if (!row->msg[0]) n += snprintf(buf + n, sizeof buf - n, "-");
  for (const char *c = row->msg; *c && n < (int)sizeof buf - 40; c++) n += snprintf(buf + n, sizeof buf - n, "%02x", (unsigned char)*c);
  uint64_t ck = fnv1a(buf, (size_t)n);
  n += snprintf(buf + n, sizeof buf - n, " %016" PRIx64 "\n", ck);
  if (fwrite(buf, 1, (size_t)n, j->fp) != (size_t)n || fflush(j->fp) || fsync(fileno(j->fp)))
    return DI_FAIL(err, DI_EIO, "--journal: cannot append to '%s': %s", j->path, strerror(errno));
  return DI_OK;
}

void di_journal_close(struct di_journal *j)
{
  if (!j) return;
  fclose(j->fp);
  free(j->path);
  free(j);
}
