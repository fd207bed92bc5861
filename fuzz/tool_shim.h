/*
 * Forced include (-include) for a command's source in a tool harness:
 * exit, err and errx (and warnx, warn, to keep the messages) become
 * functions of the harness that record the status and the message and
 * jump back to it, so that one process can run the command's main once
 * per input; csvin_open and csvin_close, malloc and free are tracked so
 * that the harness can release what an exit left behind.  Only function-like uses are
 * renamed, so a variable named err is untouched.
 */
#ifndef TOOL_SHIM_H
#define TOOL_SHIM_H

#include <err.h>
#include <stdio.h>
#include <stdlib.h>

_Noreturn void fuzz_exit(int status);
_Noreturn void fuzz_errx(int status, const char *fmt, ...);
_Noreturn void fuzz_err(int status, const char *fmt, ...);
void fuzz_warnx(const char *fmt, ...);
void fuzz_warn(const char *fmt, ...);

#define exit(s)     fuzz_exit(s)
#define errx(...)   fuzz_errx(__VA_ARGS__)
#define err(...)    fuzz_err(__VA_ARGS__)
#define warnx(...)  fuzz_warnx(__VA_ARGS__)
#define warn(...)   fuzz_warn(__VA_ARGS__)

/* Readers left open by an exit are closed by the harness after the run. */
struct csvin;
struct csvin *fuzz_csvin_open(const char *path, char *err, size_t errlen);
void fuzz_csvin_close(struct csvin *in);
#define csvin_open(...)  fuzz_csvin_open(__VA_ARGS__)
#define csvin_close(...) fuzz_csvin_close(__VA_ARGS__)

/* So are the command's own allocations (its lib calls allocate apart). */
void *fuzz_malloc(size_t n);
void *fuzz_calloc(size_t n, size_t size);
void *fuzz_realloc(void *p, size_t n);
void fuzz_free(void *p);
#define malloc(...)  fuzz_malloc(__VA_ARGS__)
#define calloc(...)  fuzz_calloc(__VA_ARGS__)
#define realloc(...) fuzz_realloc(__VA_ARGS__)
#define free(...)    fuzz_free(__VA_ARGS__)

#endif
