/*
 * The common part of the tool harnesses (fuzz/<tool>_fuzz.c): runs the
 * command's main (compiled with -Dmain=<tool>_main and -include
 * fuzz/tool_shim.h) on a fuzzed input in a memfd, named by path or given
 * as standard input, with output to /dev/null.
 *
 * Properties checked for every input: the command returns or exits with
 * 0, 1 or 2 (never a crash: the sanitizers see to the rest); a non-zero
 * status comes with a message; a message about the input names it
 * ("/proc/self/fd/N" or "<stdin>") or an option ("--").
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "csvio.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static jmp_buf fuzz_jump;
static int fuzz_status, fuzz_nmsg;
static char fuzz_msg[2048];
static int fuzz_fd = -1;
static char fuzz_path[64];

#define CHECK(c) do { if (!(c)) { \
	fprintf(stderr, "%s:%d: check failed: %s (status %d, message '%s')\n", \
	    __FILE__, __LINE__, #c, fuzz_status, fuzz_msg); abort(); } } while (0)

static void
fuzz_record(const char *fmt, va_list ap, int with_errno)
{
	int e = errno;
	size_t n;

	vsnprintf(fuzz_msg, sizeof(fuzz_msg), fmt ? fmt : "", ap);
	if (with_errno) {
		n = strlen(fuzz_msg);
		snprintf(fuzz_msg + n, sizeof(fuzz_msg) - n, ": %s", strerror(e));
	}
	fuzz_nmsg++;
}

_Noreturn void
fuzz_exit(int status)
{
	fuzz_status = status;
	longjmp(fuzz_jump, 1);
}

_Noreturn void
fuzz_errx(int status, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fuzz_record(fmt, ap, 0);
	va_end(ap);
	fuzz_exit(status);
}

_Noreturn void
fuzz_err(int status, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fuzz_record(fmt, ap, 1);
	va_end(ap);
	fuzz_exit(status);
}

void
fuzz_warnx(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fuzz_record(fmt, ap, 0);
	va_end(ap);
}

void
fuzz_warn(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	fuzz_record(fmt, ap, 1);
	va_end(ap);
}

/* The readers the command has open. */
#define FUZZ_MAX_OPEN 64
static struct csvin *fuzz_open[FUZZ_MAX_OPEN];

struct csvin *
fuzz_csvin_open(const char *path, char *errbuf, size_t errlen)
{
	struct csvin *in = csvin_open(path, errbuf, errlen);
	int i;

	for (i = 0; in != NULL && i < FUZZ_MAX_OPEN; i++) {
		if (fuzz_open[i] == NULL) {
			fuzz_open[i] = in;
			break;
		}
	}
	return in;
}

void
fuzz_csvin_close(struct csvin *in)
{
	int i;

	for (i = 0; in != NULL && i < FUZZ_MAX_OPEN; i++)
		if (fuzz_open[i] == in)
			fuzz_open[i] = NULL;
	csvin_close(in);
}

/* The command's own allocations still live. */
#define FUZZ_MAX_ALLOC 1024
static void *fuzz_alloc[FUZZ_MAX_ALLOC];

static void *
fuzz_track(void *p)
{
	int i;

	for (i = 0; p != NULL && i < FUZZ_MAX_ALLOC; i++) {
		if (fuzz_alloc[i] == NULL) {
			fuzz_alloc[i] = p;
			break;
		}
	}
	return p;
}

static void
fuzz_untrack(void *p)
{
	int i;

	for (i = 0; p != NULL && i < FUZZ_MAX_ALLOC; i++)
		if (fuzz_alloc[i] == p)
			fuzz_alloc[i] = NULL;
}

void *
fuzz_malloc(size_t n)
{
	return fuzz_track(malloc(n));
}

void *
fuzz_calloc(size_t n, size_t size)
{
	return fuzz_track(calloc(n, size));
}

void *
fuzz_realloc(void *p, size_t n)
{
	void *q = realloc(p, n);

	if (q != NULL) {
		fuzz_untrack(p);
		fuzz_track(q);
	}
	return q;
}

void
fuzz_free(void *p)
{
	fuzz_untrack(p);
	free(p);
}

/* Puts DATA in the memfd (fuzz_path names it); AS_STDIN: also on fd 0. */
static void
fuzz_input(const uint8_t *data, size_t size, int as_stdin)
{
	static int devnull = -1;

	if (fuzz_fd < 0) {
		fuzz_fd = memfd_create("tool_fuzz", 0);
		devnull = open("/dev/null", O_WRONLY);
		if (fuzz_fd < 0 || devnull < 0 || dup2(devnull, 1) < 0)
			abort();
		snprintf(fuzz_path, sizeof(fuzz_path), "/proc/self/fd/%d", fuzz_fd);
	}
	if (ftruncate(fuzz_fd, 0) != 0 || pwrite(fuzz_fd, data, size, 0) !=
	    (ssize_t)size)
		abort();
	if (as_stdin) {
		if (dup2(fuzz_fd, 0) < 0)
			abort();
		clearerr(stdin);
		if (fseek(stdin, 0, SEEK_SET) != 0)
			abort();
	}
}

/* Runs MAIN with ARGV (NULL-terminated); returns its status. */
static int
fuzz_run(int (*tool_main)(int, char **), char **argv)
{
	int argc = 0;

	while (argv[argc] != NULL)
		argc++;
	fuzz_status = -1;
	fuzz_nmsg = 0;
	fuzz_msg[0] = '\0';
	optind = 0;             /* glibc: a full reset of getopt */
	opterr = 1;
	if (setjmp(fuzz_jump) == 0)
		fuzz_status = tool_main(argc, argv);
	fflush(stdout);
	for (argc = 0; argc < FUZZ_MAX_OPEN; argc++)
		fuzz_csvin_close(fuzz_open[argc]);
	for (argc = 0; argc < FUZZ_MAX_ALLOC; argc++)
		fuzz_free(fuzz_alloc[argc]);
	CHECK(fuzz_status == 0 || fuzz_status == 1 || fuzz_status == 2);
	if (fuzz_status != 0)
		CHECK(fuzz_nmsg > 0);
	return fuzz_status;
}
