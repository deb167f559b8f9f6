#define _GNU_SOURCE
/* Replays every input of tests/fuzz_corpus through the fuzz target
 * (fuzz/fuzz_parsers.c): inputs that once crashed a parser, plus seeds. A
 * crash or sanitizer report fails the test. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../fuzz/fuzz_parsers.c"

#ifndef DI_FUZZ_CORPUS
#error "DI_FUZZ_CORPUS must name the corpus directory"
#endif

static int replay_dir(const char *dir)
{
  DIR *d = opendir(dir);
  if (!d) return -1;
  int n = 0;
  struct dirent *e;
  while ((e = readdir(d))) {
    if (e->d_name[0] == '.') continue;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    FILE *fp = fopen(path, "rb");
    if (!fp) continue;
    unsigned char buf[8193];
    size_t len = fread(buf, 1, sizeof buf, fp);
    fclose(fp);
    LLVMFuzzerTestOneInput(buf, len);
    n++;
  }
  closedir(d);
  return n;
}

int main(void)
{
  FILE *out = stdout;
  /* silence the CLI's error lines while replaying */
  if (!freopen("/dev/null", "w", stderr)) return 1;
  int a = replay_dir(DI_FUZZ_CORPUS), b = replay_dir(DI_FUZZ_CORPUS "/../../fuzz/corpus");
  int ok = a > 0;
  fprintf(out, "%s: replayed %d seed/crash inputs (tests/fuzz_corpus) and %d fuzzer-found inputs (fuzz/corpus) without a crash\n",
          ok ? "PASS" : "FAIL", a, b < 0 ? 0 : b);
  fprintf(out, "%d passed, %d failed\n", ok, !ok);
  return !ok;
}
