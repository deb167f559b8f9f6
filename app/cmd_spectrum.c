/* diskimpact spectrum: not implemented yet (placeholder so the command table is stable). */
#include <stdio.h>

#include "commands.h"

int cmd_spectrum(int argc, char **argv)
{
  (void)argc;
  (void)argv;
  fprintf(stderr, "diskimpact spectrum: not available in this build yet\n");
  return 2;
}
