/*
 * csvfast_check N SEED: the CSV reader (lib/csvio.c, whose plain lines skip
 * libcsv) against libcsv alone as the oracle, with the reader's options
 * (CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL), on N random files:
 * the same header and the same fields of every record.  The files mix
 * plain lines (the reader's own split) with quoted fields (commas, line
 * ends and doubled quotes inside), blanks to trim, empty fields, empty
 * and blank lines, LF, CRLF and CR line ends, a last line with or
 * without its end, and sizes past the reader's 64 KB chunk.
 *
 * Prints the counts and exits 1 if any file disagrees.
 */
#include <csv.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csvio.h"
#include "xorshift.h"

/* libcsv's records: fields joined by \x1f, records by \x1e. */
struct text {
	char *s;
	size_t len, cap;
};

static void
put(struct text *t, const void *p, size_t n)
{
	if (t->len + n + 1 > t->cap) {
		t->cap = 2 * (t->len + n + 1);
		if ((t->s = realloc(t->s, t->cap)) == NULL)
			abort();
	}
	memcpy(t->s + t->len, p, n);
	t->len += n;
	t->s[t->len] = '\0';
}

static int nfield;

static void
oracle_field(void *s, size_t len, void *data)
{
	struct text *t = data;

	if (nfield++ > 0)
		put(t, "\x1f", 1);
	put(t, s, len);
}

static void
oracle_row(int c, void *data)
{
	(void)c;
	nfield = 0;
	put(data, "\x1e", 1);
}

/* One random field of kind U into T. */
static void
gen_field(struct text *t, uint64_t *st)
{
	static const char *plain[] = { "1.5", "-2.1683824040745385e-06", "abc", "x_y", "0", "",
		"33.99998677815093", "1e300", "NaN" };
	uint64_t u = xorshift_next(st);

	switch (u % 8) {
	case 0:
	case 1:
	case 2:
	case 3:             /* plain */
		put(t, plain[(u >> 8) % 9], strlen(plain[(u >> 8) % 9]));
		break;
	case 4:             /* blanks to trim, a blank inside */
		put(t, (u >> 8) & 1 ? " " : "\t", 1);
		put(t, "a b", 3);
		put(t, (u >> 9) & 1 ? "  " : "", (u >> 9) & 1 ? 2 : 0);
		break;
	case 5:             /* quoted, with a comma, a quote and a line end inside */
		put(t, "\"p,q\"\"r", 7);
		put(t, (u >> 8) & 1 ? "\n" : "\r\n", (u >> 8) & 1 ? 1 : 2);
		put(t, "s\"", 2);
		break;
	case 6:             /* quoted, plain inside */
		put(t, "\"42\"", 4);
		break;
	default:            /* blanks only */
		put(t, "  ", (u >> 8) % 3);
		break;
	}
}

static const char *
eol(uint64_t u)
{
	return u % 3 == 0 ? "\n" : u % 3 == 1 ? "\r\n" : "\r";
}

/* A random file of C columns into T. */
static void
gen_file(struct text *t, uint64_t *st)
{
	uint64_t u = xorshift_next(st);
	int c = 1 + (int)(u % 6), rows = (u >> 8) % 8 == 0 ? 4000 : 1 + (int)((u >> 11) % 40), i, j;
	const char *end = eol(u >> 16);     /* one kind a file, as real files */
	char name[8];

	for (j = 0; j < c; j++) {
		snprintf(name, sizeof name, "%sc%d", j ? "," : "", j);
		put(t, name, strlen(name));
	}
	put(t, end, strlen(end));
	for (i = 0; i < rows; i++) {
		u = xorshift_next(st);
		if (u % 13 == 0)
			put(t, end, strlen(end));              /* an empty line */
		for (j = 0; j < c; j++) {
			if (j)
				put(t, ",", 1);
			gen_field(t, st);
		}
		if (i + 1 < rows || (u >> 8) & 1)
			put(t, end, strlen(end));
	}
}

/* The reader's records of file PATH (C columns) into T; 0, or -1. */
static int
read_back(const char *path, struct text *t)
{
	char err[CSVIO_ERRLEN];
	struct csvin *in = csvin_open(path, err, sizeof err);
	int r, j, n;

	if (in == NULL || csvin_read_header(in) != 0) {
		if (in)
			csvin_close(in);
		return -1;
	}
	n = csvin_ncols(in);
	for (j = 0; j < n; j++) {
		if (j)
			put(t, "\x1f", 1);
		put(t, csvin_colname(in, j), strlen(csvin_colname(in, j)));
	}
	put(t, "\x1e", 1);
	while ((r = csvin_next(in)) == 1) {
		for (j = 0; j < n; j++) {
			if (j)
				put(t, "\x1f", 1);
			put(t, csvin_field(in, j), strlen(csvin_field(in, j)));
		}
		put(t, "\x1e", 1);
	}
	csvin_close(in);
	return r < 0 ? -1 : 0;
}

int
main(int argc, char **argv)
{
	long n = argc > 1 ? atol(argv[1]) : 1000, i, bad = 0, big = 0;
	uint64_t st = argc > 2 ? strtoull(argv[2], NULL, 10) : 1;
	char path[] = "/tmp/csvfast_checkXXXXXX";
	int fd = mkstemp(path);

	if (fd < 0 || st == 0)
		return 2;
	for (i = 0; i < n; i++) {
		struct text file = { 0 }, want = { 0 }, got = { 0 };
		struct csv_parser p;
		FILE *f;

		gen_file(&file, &st);
		big += file.len > 65536;
		if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0)
			return 2;
		nfield = 0;
		if (csv_parse(&p, file.s, file.len, oracle_field, oracle_row, &want) != file.len ||
		    csv_fini(&p, oracle_field, oracle_row, &want) != 0)
			return 2;       /* the generator writes valid CSV only */
		csv_free(&p);
		if ((f = fopen(path, "wb")) == NULL || fwrite(file.s, 1, file.len, f) != file.len ||
		    fclose(f) != 0)
			return 2;
		if (read_back(path, &got) != 0 || got.len != want.len ||
		    memcmp(got.s, want.s, want.len) != 0) {
			if (bad++ < 5)
				fprintf(stderr, "csvfast_check: file %ld (%zu bytes) read differently\n", i,
				    file.len);
		}
		free(file.s);
		free(want.s);
		free(got.s);
	}
	close(fd);
	unlink(path);
	printf("%ld files (%ld past 64 KB): %ld not as libcsv\n", n, big, bad);
	return bad != 0;
}
