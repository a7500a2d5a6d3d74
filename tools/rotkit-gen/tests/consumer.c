/* A C99 translation unit using a header written by rotkit-gen (tools/rotkit-gen/tests):
 * compiled with gcc (and clang) -std=c99 -Wall -Wextra -Wpedantic -Werror, then run. It recomputes
 * the FNV-1a checksum of the table's bytes and compares it and the entry count with the header's
 * macros, so the header's metadata is checked by an independent implementation in C.
 * Build: -DROTKIT_GEN_HEADER='"x.h"' -DTABLE=name -DTABLE_SIZE=NAME_SIZE -DTABLE_FNV1A=NAME_FNV1A */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include ROTKIT_GEN_HEADER

int main(void) {
  const unsigned char* bytes = (const unsigned char*)TABLE;
  const uint16_t one = 1;
  unsigned char first = 0;
  uint32_t h = 2166136261u; /* FNV-1a 32-bit offset basis (Fowler, Noll, Vo) */
  size_t i;
  /* The checksum is defined over little-endian bytes: memory order equals it on such a host,
   * and the entries hold no padding ({x, y} of one type). */
  memcpy(&first, &one, 1);
  if (first != 1) {
    puts("big-endian host: the byte-order check below does not apply");
    return 1;
  }
  if (sizeof TABLE / sizeof TABLE[0] != TABLE_SIZE) {
    printf("entry count %lu differs from the header's %lu\n", (unsigned long)(sizeof TABLE / sizeof TABLE[0]),
           (unsigned long)TABLE_SIZE);
    return 1;
  }
  for (i = 0; i < sizeof TABLE; ++i) h = (h ^ bytes[i]) * 16777619u; /* FNV-1a 32-bit prime */
  if (h != TABLE_FNV1A) {
    printf("FNV-1a of the table's bytes is 0x%08lx, the header says 0x%08lx\n", (unsigned long)h,
           (unsigned long)TABLE_FNV1A);
    return 1;
  }
  printf("%lu entries, %lu bytes, FNV-1a 0x%08lx: as the header states\n", (unsigned long)TABLE_SIZE,
         (unsigned long)sizeof TABLE, (unsigned long)h);
  return 0;
}
