/* Sweep journal (diskimpact/sweep.h): crash-safe record of finished tasks.
 *
 * Format (text, one line per record):
 *   header: "# diskimpact-journal 2 fingerprint <16 hex> tasks <n>"
 *   record: "T <k> <status> <iv> <itheta> <sample> <14 result fields> <msg> <fnv 16 hex>"
 * <msg> is the failure message in hex, or "-" when it is empty (every
 * successful task). The checksum is FNV-1a over the sweep's fingerprint and
 * the record text, so a record is keyed by its task index and by every
 * parameter that changes a result: a record copied from another sweep's
 * journal fails its checksum. A record is accepted only if its task index is
 * one of this sweep's tasks and its (iv, itheta, sample) are that task's.
 * Doubles are written as C99 hex floats (%a), so a resumed table is bitwise
 * identical to an uninterrupted one. Each record is flushed and fsync'd.
 *
 * On resume every valid record is kept, wherever it is; a torn last record
 * (a kill during the write) or a corrupt one is dropped, its task run again,
 * and the journal is rewritten without it through a temporary and a rename,
 * so a kill during the repair loses nothing either. What was dropped, and
 * where, is reported to the caller (struct di_journal_report). */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "diskimpact/io.h"
#include "diskimpact/sweep.h"

struct di_journal {
  FILE *fp;
  char *path;
  int ntasks;
  char key[17];   /* fingerprint, hex: part of every checksum */
};

static uint64_t fnv1a(uint64_t h, const char *p, size_t n)
{
  for (size_t i = 0; i < n; i++) {
    h ^= (unsigned char)p[i];
    h *= 1099511628211ull;
  }
  return h;
}

static uint64_t record_sum(const char *key, const char *rec, size_t n)
{
  uint64_t h = fnv1a(14695981039346656037ull, key, strlen(key));
  h = fnv1a(h, "|", 1);
  return fnv1a(h, rec, n);
}

#define NRES 14

static void res_to_array(const struct di_impact_result *r, double *a)
{
  a[0] = r->v_in; a[1] = r->v_out; a[2] = r->e; a[3] = r->contact_time; a[4] = r->t_end;
  a[5] = r->y_gap; a[6] = r->peak_force; a[7] = r->max_h; a[8] = r->energy_error; a[9] = r->e0;
  a[10] = (double)r->steps; a[11] = (double)r->force_evals; a[12] = r->defects; a[13] = r->defects_max;
}

static int array_to_res(const double *a, struct di_impact_result *r)
{
  memset(r, 0, sizeof *r);
  /* counts must be whole, non-negative and representable */
  if (!(a[10] >= 0 && a[10] <= 9e15 && a[10] == floor(a[10]))) return -1;
  if (!(a[11] >= 0 && a[11] <= 9e15 && a[11] == floor(a[11]))) return -1;
  if (!(a[12] >= -1 && a[12] <= 2e9 && a[12] == floor(a[12]))) return -1;
  if (!(a[13] >= -1 && a[13] <= 2e9 && a[13] == floor(a[13]))) return -1;
  r->v_in = a[0]; r->v_out = a[1]; r->e = a[2]; r->contact_time = a[3]; r->t_end = a[4];
  r->y_gap = a[5]; r->peak_force = a[6]; r->max_h = a[7]; r->energy_error = a[8]; r->e0 = a[9];
  r->steps = (size_t)a[10]; r->force_evals = (size_t)a[11]; r->defects = (int)a[12]; r->defects_max = (int)a[13];
  return 0;
}

/* Parse one record line (without the newline) of the sweep s. 0 on success,
 * else -1 with *why set. */
static int parse_record(char *line, const char *key, const struct di_sweep_spec *s, int *k, struct di_sweep_row *row,
                        const char **why)
{
  const int ntasks = di_sweep_ntasks(s);
  *why = "not a record";
  char *sp = strrchr(line, ' ');
  if (!sp || line[0] != 'T' || line[1] != ' ') return -1;
  char *end;
  *why = "bad checksum";
  if (strlen(sp + 1) != 16) return -1;
  errno = 0;
  uint64_t ck = strtoull(sp + 1, &end, 16);
  if (*end != '\0' || errno) return -1;
  if (record_sum(key, line, (size_t)(sp - line)) != ck) return -1;
  *why = "malformed fields";
  *sp = '\0';
  char *save = NULL, *tok = strtok_r(line + 2, " ", &save);
  long iv[5];
  for (int i = 0; i < 5; i++) {
    if (!tok) return -1;
    errno = 0;
    iv[i] = strtol(tok, &end, 10);
    if (*end || errno) return -1;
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
  *why = "task index outside this sweep's task list";
  if (iv[0] < 0 || iv[0] >= ntasks) return -1;
  int tv, tt, ts;
  di_sweep_task(s, (int)iv[0], &tv, &tt, &ts);
  *why = "indices do not match the task";
  if (iv[2] != tv || iv[3] != tt || iv[4] != ts) return -1;
  *why = "impossible status";
  if (!(iv[1] == DI_OK || iv[1] == DI_EINVAL || iv[1] == DI_ENUMERIC || iv[1] == DI_ENOMEM || iv[1] == DI_EIO ||
        iv[1] == DI_ELIB))
    return -1;
  memset(row, 0, sizeof *row);
  *why = "malformed result fields";
  if (array_to_res(a, &row->res)) return -1;
  *k = (int)iv[0];
  row->status = (int)iv[1];
  row->iv = tv;
  row->itheta = tt;
  row->sample = ts;
  *why = "malformed message";
  size_t hl = strlen(tok);
  if (strcmp(tok, "-") != 0) {
    if (hl % 2 || hl / 2 >= sizeof row->msg) return -1;
    for (size_t i = 0; i < hl / 2; i++) {
      unsigned v;
      char hex[3] = { tok[2 * i], tok[2 * i + 1], 0 };
      if (sscanf(hex, "%2x", &v) != 1 || !v) return -1;
      row->msg[i] = (char)v;
    }
  }
  row->done = 1;
  return 0;
}

static void write_header(FILE *fp, const char *key, int nt)
{
  fprintf(fp, "# diskimpact-journal 2 fingerprint %s tasks %d\n", key, nt);
}

/* Rewrite path as header + the kept record lines, through a temporary. */
static int rewrite(const char *path, const char *key, int nt, char **lines, int nlines, struct di_error *err)
{
  struct di_outfile o;
  int rc = di_outfile_open(&o, path, err);
  if (rc) return rc;
  write_header(o.fp, key, nt);
  for (int i = 0; i < nlines; i++)
    if (lines[i]) fprintf(o.fp, "%s\n", lines[i]);
  return di_outfile_commit(&o, err);
}

/* One sweep per journal: an exclusive lock, refused (not waited for) when held. */
static int lock(FILE *fp, const char *path, struct di_error *err)
{
  if (flock(fileno(fp), LOCK_EX | LOCK_NB) == 0) return DI_OK;
  if (errno == EWOULDBLOCK)
    return DI_FAIL(err, DI_EINVAL, "--journal: '%s' is in use by another running sweep; wait for it or name another file", path);
  return DI_OK;   /* a file system without locks: go on unlocked */
}

/* A new journal: created, locked, its header written and synced. */
static int journal_create(const char *path, const char *key, int nt, FILE **out, struct di_error *err)
{
  FILE *fp = fopen(path, "w+");
  if (!fp) return DI_FAIL(err, DI_EIO, "--journal: cannot create '%s': %s", path, strerror(errno));
  int rc = lock(fp, path, err);
  if (rc) {
    fclose(fp);
    return rc;
  }
  write_header(fp, key, nt);
  if (fflush(fp) || fsync(fileno(fp))) {
    fclose(fp);
    return DI_FAIL(err, DI_EIO, "--journal: cannot write '%s': %s", path, strerror(errno));
  }
  *out = fp;
  return DI_OK;
}

/* The records after the header: valid ones mark their rows done and are kept
 * (kept[], malloc'd lines); dropped ones are counted in rep and set *dirty. */
static int read_records(FILE *fp, const char *key, const struct di_sweep_spec *s, struct di_sweep_row *rows,
                        struct di_journal_report *rep, char ***keptp, int *nkeptp, int *dirty, struct di_error *err)
{
  char *line = NULL, **kept = NULL;
  size_t cap = 0;
  ssize_t n;
  int nkept = 0, capk = 0, lineno = 1, rc = DI_OK;
  while ((n = getline(&line, &cap, fp)) > 0) {
    lineno++;
    int torn = line[n - 1] != '\n';
    if (!torn) line[n - 1] = '\0';
    char *copy = torn ? NULL : strdup(line);
    int k = -1;
    struct di_sweep_row r;
    const char *why = "torn (no end of line): written when the run was killed";
    if (torn || !copy || parse_record(line, key, s, &k, &r, &why) != 0) {
      free(copy);
      *dirty = 1;
      if (torn) rep->torn++;
      else rep->corrupt++;
      if (!rep->first_bad_line) {
        rep->first_bad_line = lineno;
        snprintf(rep->why, sizeof rep->why, "%s", why);
      }
      continue;
    }
    if (rows[k].done) {   /* a second record of one task: keep the first */
      free(copy);
      rep->duplicate++;
      *dirty = 1;
      continue;
    }
    rows[k] = r;
    rep->resumed++;
    if (nkept == capk) {
      capk = capk ? 2 * capk : 256;
      char **nk = realloc(kept, sizeof *nk * (size_t)capk);
      if (!nk) { free(copy); rc = DI_FAIL(err, DI_ENOMEM, "out of memory reading the journal"); break; }
      kept = nk;
    }
    kept[nkept++] = copy;
  }
  free(line);
  *keptp = kept;
  *nkeptp = nkept;
  return rc;
}

/* An existing journal: locked, its header checked against this sweep, its
 * valid records read (rows done), rewritten without the dropped lines. */
static int journal_resume(FILE *fp, const char *path, const char *key, const char *header, const struct di_sweep_spec *s,
                          struct di_sweep_row *rows, struct di_journal_report *rep, FILE **out, struct di_error *err)
{
  const int nt = di_sweep_ntasks(s);
  int rc = lock(fp, path, err);
  if (rc) {
    fclose(fp);
    return rc;
  }
  char *line = NULL;
  size_t cap = 0;
  ssize_t n = getline(&line, &cap, fp);
  if (n <= 0 || line[n - 1] != '\n' || (line[n - 1] = '\0', strcmp(line, header) != 0)) {
    int ours = n > 0 && strncmp(line, "# diskimpact-journal ", 21) == 0;
    free(line);
    fclose(fp);
    if (!ours) return DI_FAIL(err, DI_EINVAL, "--journal: '%s' is empty or not a diskimpact journal; remove it or name another file", path);
    return DI_FAIL(err, DI_EINVAL, "--journal: '%s' belongs to a different sweep (parameters, speeds, seed, parity or version differ); remove it or name another file", path);
  }
  free(line);
  char **kept = NULL;
  int nkept = 0, dirty = 0;
  rc = read_records(fp, key, s, rows, rep, &kept, &nkept, &dirty, err);
  if (!rc && dirty) {
    fclose(fp);
    fp = NULL;
    rc = rewrite(path, key, nt, kept, nkept, err);
    if (!rc && !(fp = fopen(path, "r+"))) rc = DI_FAIL(err, DI_EIO, "--journal: cannot reopen '%s': %s", path, strerror(errno));
    if (!rc) rc = lock(fp, path, err);
  }
  for (int i = 0; i < nkept; i++) free(kept[i]);
  free(kept);
  if (rc) {
    if (fp) fclose(fp);
    for (int k = 0; k < nt; k++) rows[k].done = 0;
    return rc;
  }
  if (fseek(fp, 0, SEEK_END) != 0) {
    fclose(fp);
    return DI_FAIL(err, DI_EIO, "--journal: cannot seek in '%s': %s", path, strerror(errno));
  }
  *out = fp;
  return DI_OK;
}

int di_journal_open(const char *path, const struct di_sweep_spec *s, struct di_sweep_row *rows,
                    struct di_journal **out, struct di_journal_report *rep, struct di_error *err)
{
  *out = NULL;
  memset(rep, 0, sizeof *rep);
  const int nt = di_sweep_ntasks(s);
  char key[17];
  snprintf(key, sizeof key, "%016" PRIx64, di_sweep_fingerprint(s));
  char header[128];
  snprintf(header, sizeof header, "# diskimpact-journal 2 fingerprint %s tasks %d", key, nt);
  int rc = di_output_check("--journal", path, 1, err);
  if (rc) return rc;
  FILE *fp = fopen(path, "r+");
  if (!fp && errno == ENOENT) rc = journal_create(path, key, nt, &fp, err);
  else if (!fp) return DI_FAIL(err, DI_EIO, "--journal: cannot open '%s': %s", path, strerror(errno));
  else rc = journal_resume(fp, path, key, header, s, rows, rep, &fp, err);
  if (rc) return rc;
  struct di_journal *j = calloc(1, sizeof *j);
  if (!j || !(j->path = strdup(path))) {
    free(j);
    fclose(fp);
    return DI_FAIL(err, DI_ENOMEM, "out of memory");
  }
  j->fp = fp;
  j->ntasks = nt;
  memcpy(j->key, key, sizeof key);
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
  uint64_t ck = record_sum(j->key, buf, (size_t)n);
  n += snprintf(buf + n, sizeof buf - n, " %016" PRIx64 "\n", ck);
  if (fwrite(buf, 1, (size_t)n, j->fp) != (size_t)n || fflush(j->fp) || fsync(fileno(j->fp)))
    return DI_FAIL(err, DI_EIO, "--journal: cannot append to '%s': %s", j->path, strerror(errno));
  return DI_OK;
}

int di_journal_close(struct di_journal *j, struct di_error *err)
{
  if (!j) return DI_OK;
  int rc = DI_OK;
  if (fclose(j->fp) != 0) rc = DI_FAIL(err, DI_EIO, "--journal: error closing '%s': %s", j->path, strerror(errno));
  free(j->path);
  free(j);
  return rc;
}
