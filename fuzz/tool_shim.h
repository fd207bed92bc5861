/*
 * Forced include (-include) for a command's source in a tool harness:
 * exit, err and errx (and warnx, warn, to keep the messages) become
 * functions of the harness that record the status and the message and
 * jump back to it, so that one process can run the command's main once
 * per input; csvin_open and csvin_close are counted so that the harness
 * can close what an exit left open.  Only function-like uses are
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

#endif
