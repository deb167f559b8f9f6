/* Placeholder until model B lands: reports that it is not built yet. */
#include "diskimpact/modal.h"

#include <stdlib.h>

int di_modal_create(const struct di_modal_params *par, struct di_modal **out, struct di_error *err)
{
  (void)par;
  *out = NULL;
  return DI_FAIL(err, DI_EINVAL, "--model modal is not available in this build yet");
}

void di_modal_free(struct di_modal *m) { (void)m; }
int di_modal_nmodes(const struct di_modal *m) { (void)m; return 0; }

static size_t stub_work(const struct di_body *b) { (void)b; return 0; }
const struct di_model di_model_modal = { .name = "modal", .doc = "model B: continuum disk in free-vibration modes (not built yet)",
                                         .work_size = stub_work };
