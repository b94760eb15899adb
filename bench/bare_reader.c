/* The reference for behaved's CPU and sense-to-act on a pty: the least a program can do
 * with the same stream. It blocks in read(), finds each frame by its header, length byte
 * and checksum, and writes one Drive Direct per frame; it proves nothing and decides nothing.
 *   bare_reader DEVICE SECONDS STREAM_BYTE...   (the stream request's bytes after 148) */
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

static double now_s(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static int by_value(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: bare_reader DEVICE SECONDS STREAM_BYTE...\n");
    return 2;
  }
  const int fd = open(argv[1], O_RDWR | O_NOCTTY);
  if (fd < 0) {
    perror(argv[1]);
    return 1;
  }
  struct termios tio;
  tcgetattr(fd, &tio);
  cfmakeraw(&tio);
  cfsetspeed(&tio, B115200);
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  tcsetattr(fd, TCSANOW, &tio);
  uint8_t request[260] = {128, 131, 148};
  size_t size = 3;
  for (int i = 3; i < argc && size < sizeof request; ++i)
    request[size++] = (uint8_t)atoi(argv[i]);
  if (write(fd, request, size) != (ssize_t)size) return 1;

  const uint8_t drive[5] = {145, 0, 100, 0, 100};
  static double latency_s[100000];
  size_t frames = 0;
  size_t have = 0, want = 0; /* bytes of the frame so far; its whole length once known */
  unsigned sum = 0;
  const double end = now_s() + atof(argv[2]);
  uint8_t buffer[512];
  while (now_s() < end) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    const double arrived = now_s();
    for (ssize_t i = 0; i < n; ++i) {
      const uint8_t b = buffer[i];
      if (have == 0 && b != 19) continue;
      ++have;
      sum += b;
      if (have == 2) want = (size_t)b + 3;
      if (want == 0 || have < want) continue;
      if ((sum & 0xFF) == 0) {
        if (write(fd, drive, sizeof drive) != sizeof drive) return 1;
        if (frames < sizeof latency_s / sizeof latency_s[0]) latency_s[frames] = now_s() - arrived;
        ++frames;
      }
      have = want = 0;
      sum = 0;
    }
  }
  const size_t kept = frames < 100000 ? frames : 100000;
  qsort(latency_s, kept, sizeof latency_s[0], by_value);
  if (kept > 0)
    printf("bare reader: %zu frames; read-to-write p50 %.1f us, p99 %.1f us\n", frames,
           1e6 * latency_s[kept / 2], 1e6 * latency_s[kept * 99 / 100]);
  return 0;
}
