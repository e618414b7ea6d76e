/* bench_cli's lowest baseline process: a C program that starts, writes a line and exits. */
#include <stdio.h>

int main(void) {
  puts("hello, world");
  return 0;
}
