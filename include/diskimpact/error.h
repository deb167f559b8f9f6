/* diskimpact/error.h — error reporting: status codes plus a message with file/line.
 * The library never exits or aborts; every fallible call returns a status and
 * fills a struct di_error that the caller (usually the CLI) turns into a message. */
#ifndef DISKIMPACT_ERROR_H
#define DISKIMPACT_ERROR_H

enum di_status {
  DI_OK = 0,
  DI_EINVAL = 2,     /* bad input (option out of range, malformed value) */
  DI_ENUMERIC = 3,   /* numerical failure: NaN, energy blow-up, no separation */
  DI_ENOMEM = 4,     /* allocation failed */
  DI_EIO = 5,        /* file could not be written or read */
  DI_EINTR = 6,      /* interrupted by a signal; partial results */
  DI_ELIB = 7        /* an external library (GSL, LAPACK) reported failure */
};

struct di_error {
  int code;          /* enum di_status */
  const char *file;  /* source file that raised it */
  int line;          /* source line */
  char msg[512];     /* one line, no trailing newline */
};

/* Set err (if non-NULL) and return code. printf-style message. */
int di_error_set(struct di_error *err, int code, const char *file, int line,
                 const char *fmt, ...) __attribute__((format(printf, 5, 6)));

#define DI_FAIL(err, code, ...) di_error_set((err), (code), __FILE__, __LINE__, __VA_ARGS__)

/* Turn GSL's abort-on-error handler off (idempotent; call once at start-up). */
void di_gsl_quiet(void);

#endif
