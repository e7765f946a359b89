#include "semihosting.h"

namespace mps2 {

namespace {

constexpr int kSysWrite0 = 0x04, kSysExit = 0x18;
// Reasons for SYS_EXIT (Arm semihosting specification, "angel" reason codes).
constexpr unsigned kApplicationExit = 0x20026, kRunTimeErrorUnknown = 0x20023;

int call(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write(const char* text) { call(kSysWrite0, text); }

void writeInt(long value) {
  char buf[24];
  char* p = buf + sizeof buf;
  *--p = 0;
  const bool negative = value < 0;
  unsigned long u = negative ? 0ul - static_cast<unsigned long>(value) : static_cast<unsigned long>(value);
  do {
    *--p = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u);
  if (negative) *--p = '-';
  write(p);
}

void writeScientific(double v) {
  if (v != v) return write("nan");
  if (v < 0) {
    write("-");
    v = -v;
  }
  if (v > 1e300) return write("inf");
  int exponent = 0;
  if (v > 0) {
    while (v >= 10)
      v /= 10, ++exponent;
    while (v < 1)
      v *= 10, --exponent;
  }
  long digits = static_cast<long>(v * 1000 + 0.5);  // four significant digits
  if (digits >= 10000) digits /= 10, ++exponent;
  const char text[] = {static_cast<char>('0' + digits / 1000),     '.',
                       static_cast<char>('0' + digits / 100 % 10), static_cast<char>('0' + digits / 10 % 10),
                       static_cast<char>('0' + digits % 10),       0};
  write(text);
  write(exponent < 0 ? "e-" : "e+");
  if ((exponent < 0 ? -exponent : exponent) < 10) write("0");
  writeInt(exponent < 0 ? -exponent : exponent);
}

void exit(bool success) {
  // On 32-bit Arm the reason is passed in r1 itself, not through a block.
  call(kSysExit, reinterpret_cast<const void*>(success ? kApplicationExit : kRunTimeErrorUnknown));
  for (;;) {
  }
}

}  // namespace mps2
