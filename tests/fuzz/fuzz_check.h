/* A property the fuzz targets assert beyond "no crash, no sanitizer finding": a failure
 * prints what was expected and aborts, which libFuzzer reports as a crash with the input. */
#ifndef SF_FUZZ_CHECK_H
#define SF_FUZZ_CHECK_H

#include <stdio.h>
#include <stdlib.h>

#define SF_FUZZ_REQUIRE(cond, ...)                           \
  do {                                                       \
    if (!(cond)) {                                           \
      fprintf(stderr, "fuzz property failed: " __VA_ARGS__); \
      fputc('\n', stderr);                                   \
      abort();                                               \
    }                                                        \
  } while (0)

#endif /* SF_FUZZ_CHECK_H */
