// bench_cli's baseline process: a C++ program that starts (libstdc++ loaded, iostream set up), writes a line and
// exits. The flexarm tool can start no faster.
#include <iostream>

int main() { std::cout << "hello, world\n"; }
