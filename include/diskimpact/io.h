/* diskimpact/io.h — strict option parsing, provenance headers, atomic files. */
#ifndef DISKIMPACT_IO_H
#define DISKIMPACT_IO_H

#include <stdint.h>
#include <stdio.h>

#include "diskimpact/error.h"

/* Whole-string, finite double. 0 on success. */
int di_parse_double(const char *s, double *out);
/* Whole-string integer in [lo, hi]. 0 on success. */
int di_parse_long(const char *s, long lo, long hi, long *out);
/* Whole-string unsigned 64-bit integer. 0 on success. */
int di_parse_u64(const char *s, uint64_t *out);

/* A list of values: "a,b,c" or a range "lo:hi:n" (n >= 2 points, linear) or
 * "lo:hi:n:log" (geometric).  Each value must satisfy lo_ok < v <= hi_ok.
 * *vals is malloc'ed. Fills err naming `opt` on failure (DI_EINVAL). */
int di_parse_list(const char *opt, const char *s, double lo_ok, double hi_ok,
                  double **vals, int *n, struct di_error *err);

/* An output file written to "path.tmp.PID" and renamed on commit, so an
 * interrupted run never leaves a half-written file under the final name. */
struct di_outfile {
  FILE *fp;
  char *path;
  char *tmp;
};
int di_outfile_open(struct di_outfile *o, const char *path, struct di_error *err);
/* Flush, fsync, close and rename; on failure the temporary is removed. */
int di_outfile_commit(struct di_outfile *o, struct di_error *err);
/* Close and remove the temporary (no-op when not open). */
void di_outfile_abort(struct di_outfile *o);

/* Options file: lines "key = value" (or a bare "key" for a flag), '#' starts
 * a comment, blank lines are skipped; keys are option names without "--".
 * text need not be NUL-terminated. cb(ctx, key, value, line) is called for
 * each entry (value "" for a bare key); a nonzero return stops the parse with
 * that status (cb sets err). Syntax errors give DI_EINVAL naming the line. */
int di_config_parse(const char *name, const char *text, size_t len,
                    int (*cb)(void *ctx, const char *key, const char *val, int line, struct di_error *err),
                    void *ctx, struct di_error *err);

/* Version and git hash of this build. */
const char *di_version(void);
const char *di_git_hash(void);
/* "# diskimpact <version> (git <hash>)\n# command: ...\n" */
void di_write_provenance(FILE *fp, int argc, char **argv);

#endif
