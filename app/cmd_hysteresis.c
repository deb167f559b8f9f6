/* diskimpact hysteresis: not implemented yet (placeholder so the command table is stable). */
#include <stdio.h>

#include "commands.h"

int cmd_hysteresis(int argc, char **argv)
{
  (void)argc;
  (void)argv;
  fprintf(stderr, "diskimpact hysteresis: not available in this build yet\n");
  return 2;
}
