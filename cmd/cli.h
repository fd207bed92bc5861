/*
 * cli.h: the few things every command does alike, included once by each
 * cmd/<tool>.c (header-only, so that each tool stays one file plus lib/).
 *
 * Interruption: SIGINT and SIGTERM (unless ignored, as under nohup) only
 * set stop_signal; the command's row loop checks it at a row boundary,
 * flushes the whole rows and exits 128 + the signal with a message, so
 * an interrupted run never leaves half a row.  A second signal kills.
 *
 * --help and --version end through exit_after_stdout, so a failed write
 * (a full disk) exits 1 with a message instead of 0; a failed CSV write
 * ends through write_or_die.
 */
#ifndef CLI_H
#define CLI_H

#include <err.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvio.h"

/* Set by SIGINT/SIGTERM; the row loop stops at the next row boundary. */
static volatile sig_atomic_t stop_signal __attribute__((unused));

static inline void
on_stop_signal(int sig)
{
	stop_signal = sig;
}

static inline void
catch_stop_signals(void)
{
	static const int sigs[] = { SIGINT, SIGTERM };
	struct sigaction sa, old;
	size_t i;

	memset(&sa, 0, sizeof(sa));
	sa.sa_handler = on_stop_signal;
	sa.sa_flags = SA_RESTART | SA_RESETHAND;
	sigemptyset(&sa.sa_mask);
	for (i = 0; i < sizeof(sigs) / sizeof(sigs[0]); i++)
		if (sigaction(sigs[i], NULL, &old) == 0 &&
		    old.sa_handler != SIG_IGN)
			sigaction(sigs[i], &sa, NULL);
}

/* Ends a --help or --version run: exit 0, or 1 when stdout failed. */
_Noreturn static inline void
exit_after_stdout(void)
{
	if (fflush(stdout) != 0 || ferror(stdout))
		err(1, "write error");
	exit(0);
}

/*
 * Usage errors, alike in every filter: the command sets cli_usage_text
 * to its synopsis first thing in main; cli_usage prints it on stderr and
 * exits 2, cli_bad_option says why first.  --help and --version use the
 * option values CLI_OPT_HELP and CLI_OPT_VERSION, and the switch over
 * getopt_long's result ends in
 *     default: cli_other_option(ch, argv, "prog");
 * which answers those two and getopt's complaints (a missing value, an
 * unknown option, named as the user wrote it).
 */
enum { CLI_OPT_HELP = 1000, CLI_OPT_VERSION };

static const char *cli_usage_text __attribute__((unused)) = "";

_Noreturn static inline void
cli_usage(void)
{
	fputs(cli_usage_text, stderr);
	exit(2);
}

_Noreturn static inline void
cli_bad_option(const char *msg)
{
	warnx("%s", msg);
	cli_usage();
}

_Noreturn static inline void
cli_other_option(int ch, char *argv[], const char *prog)
{
	if (ch == CLI_OPT_HELP) {
		fputs(cli_usage_text, stdout);
		exit_after_stdout();
	}
	if (ch == CLI_OPT_VERSION) {
		printf("%s %s\n", prog, DYNCOUPLE_VERSION);
		exit_after_stdout();
	}
	warnx(ch == ':' ? "%s: missing value" : "%s: unknown option",
	    argv[optind - 1]);
	cli_usage();
}

/* After the options: at most MAX operands (ARGC, ARGV past them). */
static inline void
cli_max_operands(int argc, char *argv[], int max)
{
	if (argc > max) {
		warnx("%s: extra operand", argv[max]);
		cli_usage();
	}
}

/* A failed csvout call (STATUS != 0) ends the run: exit 1 with its reason. */
static inline void
write_or_die(struct csvout *out, int status)
{
	if (status != 0)
		errx(1, "%s", out->err[0] ? out->err : "write error");
}

#endif
