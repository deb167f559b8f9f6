/* Options files: "key = value" lines (diskimpact/io.h). */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "diskimpact/io.h"

#define DI_CONFIG_MAX (1 << 20)   /* 1 MiB: an options file, not a data file */
#define DI_LINE_MAX 4096

static char *trim(char *a, char *b)   /* [a, b) -> NUL-terminated, no outer blanks */
{
  while (a < b && isspace((unsigned char)*a)) a++;
  while (b > a && isspace((unsigned char)b[-1])) b--;
  *b = '\0';
  return a;
}

int di_config_parse(const char *name, const char *text, size_t len,
                    int (*cb)(void *ctx, const char *key, const char *val, int line, struct di_error *err),
                    void *ctx, struct di_error *err)
{
  if (len > DI_CONFIG_MAX)
    return DI_FAIL(err, DI_EINVAL, "%s: larger than 1 MiB; an options file holds 'key = value' lines", name);
  char line[DI_LINE_MAX + 1];
  size_t pos = 0;
  int lineno = 0;
  while (pos < len) {
    lineno++;
    size_t end = pos;
    while (end < len && text[end] != '\n') end++;
    size_t n = end - pos;
    if (n > DI_LINE_MAX)
      return DI_FAIL(err, DI_EINVAL, "%s:%d: line longer than %d characters", name, lineno, DI_LINE_MAX);
    memcpy(line, text + pos, n);
    line[n] = '\0';
    pos = end < len ? end + 1 : end;
    if (memchr(line, '\0', n))
      return DI_FAIL(err, DI_EINVAL, "%s:%d: contains a NUL byte; an options file is text", name, lineno);
    char *hash = strchr(line, '#');
    char *stop = hash ? hash : line + n;
    char *eq = memchr(line, '=', (size_t)(stop - line));
    char *key, *val;
    if (eq) {
      key = trim(line, eq);
      val = trim(eq + 1, stop);
      if (!*val)
        return DI_FAIL(err, DI_EINVAL, "%s:%d: '%s =' has no value; write 'key = value'", name, lineno, key);
    } else {
      key = trim(line, stop);
      val = key + strlen(key);   /* "" */
    }
    if (!*key) {
      if (eq) return DI_FAIL(err, DI_EINVAL, "%s:%d: '= value' has no key; write 'key = value'", name, lineno);
      continue;   /* blank or comment */
    }
    for (const char *c = key; *c; c++)
      if (!(isalnum((unsigned char)*c) || *c == '-' || *c == '_'))
        return DI_FAIL(err, DI_EINVAL, "%s:%d: '%s' is not an option name (letters, digits, '-'); write 'key = value'",
                       name, lineno, key);
    int rc = cb(ctx, key, val, lineno, err);
    if (rc) return rc;
  }
  return DI_OK;
}
