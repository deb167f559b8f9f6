#include "reproduce.h"
int fig5_run(struct repro_ctx *rc, const struct repro_figure *f, struct di_error *err) { return DI_FAIL(err, DI_EINVAL, "todo"); }
