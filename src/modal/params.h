/* Model B's parameter table and construction hooks (params.c), spliced into
 * the di_model_modal descriptor by one line. */
#ifndef DI_MODAL_PARAMS_H
#define DI_MODAL_PARAMS_H

#include <stddef.h>

#include "diskimpact/body.h"

extern const struct di_param di_modal_param_table[];
int di_modal_create_hook(const void *params, struct di_body **out, struct di_error *err);
void di_modal_estimate_hook(const void *params, struct di_body_estimate *e);
void di_modal_resolve_hook(void *params, double temperature);

#define DI_MODAL_DESCRIPTOR_PARAMS                                                                         \
  .body = "disk", .params = di_modal_param_table, .params_size = sizeof(struct di_modal_params),           \
  .params_offset = offsetof(struct di_body_params, modal), .create = di_modal_create_hook,                 \
  .estimate = di_modal_estimate_hook, .params_resolve = di_modal_resolve_hook

#endif
