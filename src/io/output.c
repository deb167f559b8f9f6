/* Atomic output files and provenance headers. */
#include "diskimpact/io.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "di_version.h"

const char *di_version(void) { return DI_VERSION; }
const char *di_git_hash(void) { return DI_GIT_HASH; }

int di_outfile_open(struct di_outfile *o, const char *path, struct di_error *err)
{
  o->fp = NULL;
  o->path = strdup(path);
  size_t n = strlen(path) + 32;
  o->tmp = malloc(n);
  if (!o->path || !o->tmp) {
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    return DI_FAIL(err, DI_ENOMEM, "out of memory");
  }
  snprintf(o->tmp, n, "%s.tmp.%ld", path, (long)getpid());
  o->fp = fopen(o->tmp, "w");
  if (!o->fp) {
    int e = errno;
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    return DI_FAIL(err, DI_EIO, "cannot write '%s': %s", path, strerror(e));
  }
  return DI_OK;
}

int di_outfile_commit(struct di_outfile *o, struct di_error *err)
{
  int rc = DI_OK;
  if (!o->fp) return DI_OK;
  if (fflush(o->fp) != 0 || fsync(fileno(o->fp)) != 0 || ferror(o->fp)) {
    rc = DI_FAIL(err, DI_EIO, "error writing '%s': %s", o->path, strerror(errno));
    fclose(o->fp);
  } else if (fclose(o->fp) != 0) {
    rc = DI_FAIL(err, DI_EIO, "error closing '%s': %s", o->path, strerror(errno));
  } else if (rename(o->tmp, o->path) != 0) {
    rc = DI_FAIL(err, DI_EIO, "cannot rename to '%s': %s", o->path, strerror(errno));
  }
  o->fp = NULL;
  if (rc) remove(o->tmp);
  free(o->path);
  free(o->tmp);
  o->path = o->tmp = NULL;
  return rc;
}

void di_outfile_abort(struct di_outfile *o)
{
  if (o->fp) {
    fclose(o->fp);
    remove(o->tmp);
  }
  o->fp = NULL;
  free(o->path);
  free(o->tmp);
  o->path = o->tmp = NULL;
}

void di_write_provenance(FILE *fp, int argc, char **argv)
{
  fprintf(fp, "# diskimpact %s (git %s)\n# command:", DI_VERSION, DI_GIT_HASH);
  for (int i = 0; i < argc; i++) fprintf(fp, " %s", argv[i]);
  fputc('\n', fp);
}
