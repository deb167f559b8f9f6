/* Error reporting (see diskimpact/error.h). */
#include "diskimpact/error.h"

#include <gsl/gsl_errno.h>
#include <stdarg.h>
#include <stdio.h>

int di_error_set(struct di_error *err, int code, const char *file, int line,
                 const char *fmt, ...)
{
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
    err->code = code;
    err->file = file;
    err->line = line;
  }
  return code;
}

void di_gsl_quiet(void) { gsl_set_error_handler_off(); }
