/*
 * csvcat: a test driver for the CSV layer.  Reads a CSV (operand or
 * stdin) and writes it back through csvout.  With -n every field must be
 * a number and is written as one (so the round trip is checked); with
 * -c NAME only that column is required and copied.  Messages as the tools
 * print them: "csvcat: file:line: column: reason: 'value'", exit 1.
 */
#include <err.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csvio.h"

static struct csvout out;

int
main(int argc, char *argv[])
{
	char err[CSVIO_ERRLEN];
	struct csvin *in;
	const char *only = NULL;
	int numeric = 0, ch, i, r, c = -1;
	const char *names[CSVIO_MAX_COLUMNS];

	while ((ch = getopt(argc, argv, "nc:")) != -1) {
		switch (ch) {
		case 'n': numeric = 1; break;
		case 'c': only = optarg; break;
		default: return 2;
		}
	}
	argc -= optind;
	argv += optind;
	in = csvin_open(argc > 0 ? argv[0] : "-", err, sizeof(err));
	if (in == NULL)
		errx(1, "%s", err);
	if (csvin_read_header(in) != 0)
		errx(1, "%s", csvin_error(in));
	csvout_init(&out, 1, 0);
	if (only != NULL) {
		if ((c = csvin_require(in, only)) < 0)
			errx(1, "%s", csvin_error(in));
		names[0] = only;
		r = csvout_header(&out, names, 1);
	} else {
		for (i = 0; i < csvin_ncols(in); i++)
			names[i] = csvin_colname(in, i);
		r = csvout_header(&out, names, csvin_ncols(in));
	}
	if (r != 0)
		errx(1, "%s", out.err);
	while ((r = csvin_next(in)) == 1) {
		int lo = c >= 0 ? c : 0, hi = c >= 0 ? c + 1 : csvin_ncols(in);

		for (i = lo; i < hi; i++) {
			double v;

			if (numeric) {
				if (csvin_number(in, i, &v) != 0)
					errx(1, "%s", csvin_error(in));
				r = csvout_num(&out, v);
			} else {
				r = csvout_str(&out, csvin_field(in, i));
			}
			if (r != 0)
				errx(1, "%s", out.err);
		}
		if (csvout_end_row(&out) != 0)
			errx(1, "%s", out.err);
	}
	if (r < 0)
		errx(1, "%s", csvin_error(in));
	csvin_close(in);
	if (csvout_flush(&out) != 0)
		errx(1, "%s", out.err);
	return 0;
}
