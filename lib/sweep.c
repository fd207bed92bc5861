/* sweep: cases, columns, checks and job lines; see sweep.h. */
#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "csvio.h"
#include "sweep.h"

#define ARGS_PER_CHECK 2000     /* option words per validation run */

const char *const sweep_tool_name[SWEEP_NTOOLS] = {
	"d0calc", "gapref", "trainsim", "metrics"
};

/* Options no case may set: they stop the tool or change its output's form. */
static const char *const reserved[] = {
	"help", "version", "print-params", "label", NULL
};

/*
 * Options several tools take that go, unqualified, to some of them only:
 * precision is the written table's (in the pipeline it would round the
 * times one tool hands the next).
 */
static const struct {
	const char *opt;
	int tools;
} unqualified[] = {
	{ "precision", 1 << SWEEP_METRICS },
};

static int
add_option(struct sweep_tools *tl, int t, const char *p, size_t k, int flag)
{
	struct sweep_toolopt *o;

	if (strbuf_grow(&tl->opt[t], &tl->cap[t], tl->n[t] + 1, sizeof(*o)) != 0)
		return -1;
	o = &tl->opt[t][tl->n[t]++];
	snprintf(o->name, sizeof(o->name), "%.*s", (int)k, p);
	o->flag = flag;
	return 0;
}

/* The "--name" words of a synopsis; "[--seed n]" takes a value, "[--coast]" not. */
static int
parse_synopsis(struct sweep_tools *tl, int t, const char *text)
{
	const char *p, *q;
	size_t k;
	int flag;

	for (p = text; (p = strstr(p, "--")) != NULL; p = q) {
		p += 2;
		q = p;
		if (!islower((unsigned char)*p))
			continue;
		for (k = 0; k < 63 && (islower((unsigned char)p[k]) ||
		    isdigit((unsigned char)p[k]) || p[k] == '-'); k++)
			;
		q = p + k;
		flag = !(q[0] == ' ' && q[1] != '|' && q[1] != '[' &&
		    q[1] != '-' && q[1] != '\n' && q[1] != ' ');
		if (add_option(tl, t, p, k, flag) != 0)
			return -1;
	}
	return 0;
}

int
sweep_tools_load(struct sweep_tools *tl, char *msg, size_t msglen)
{
	struct strbuf out;
	char *argv[3];
	int t, st, rc = SWEEP_OK;

	memset(tl, 0, sizeof(*tl));
	for (t = 0; t < SWEEP_NTOOLS && rc == SWEEP_OK; t++) {
		memset(&out, 0, sizeof(out));
		argv[0] = (char *)sweep_tool_name[t];
		argv[1] = "--help";
		argv[2] = NULL;
		if ((st = sweep_capture(argv, &out, NULL)) == -1) {
			snprintf(msg, msglen, "cannot run %s (dcsweep looks for it "
			    "beside itself, then in PATH): %s", argv[0],
			    strerror(errno));
			rc = SWEEP_DATA;
		} else if (!WIFEXITED(st) || WEXITSTATUS(st) != 0 || out.nomem) {
			snprintf(msg, msglen, "%s --help failed", argv[0]);
			rc = SWEEP_DATA;
		} else if (parse_synopsis(tl, t, strbuf_text(&out)) != 0) {
			snprintf(msg, msglen, "out of memory");
			rc = SWEEP_DATA;
		}
		strbuf_free(&out);
	}
	return rc;
}

void
sweep_tools_free(struct sweep_tools *tl)
{
	int t;

	for (t = 0; t < SWEEP_NTOOLS; t++)
		free(tl->opt[t]);
	memset(tl, 0, sizeof(*tl));
}

static const struct sweep_toolopt *
tool_option(const struct sweep_tools *tl, int t, const char *name)
{
	size_t i;

	for (i = 0; i < tl->n[t]; i++)
		if (strcmp(tl->opt[t][i].name, name) == 0)
			return &tl->opt[t][i];
	return NULL;
}

static int
in_words(const char *const *words, const char *name)
{
	int i;

	for (i = 0; words[i]; i++)
		if (strcmp(words[i], name) == 0)
			return 1;
	return 0;
}

/* The tool named before the dot of NAME, or -1. */
static int
tool_before_dot(const char *name, const char *dot)
{
	int t;

	for (t = 0; t < SWEEP_NTOOLS; t++)
		if (strlen(sweep_tool_name[t]) == (size_t)(dot - name) &&
		    strncmp(sweep_tool_name[t], name, (size_t)(dot - name)) == 0)
			return t;
	return -1;
}

int
sweep_map_column(const struct sweep_tools *tl, const char *name,
    struct sweep_column *c, char *why, size_t n)
{
	const char *dot = strchr(name, '.');
	const struct sweep_toolopt *o;
	size_t i;
	int t, want = -1;

	memset(c, 0, sizeof(*c));
	c->header = c->opt = name;
	if (dot != NULL) {
		if ((want = tool_before_dot(name, dot)) < 0) {
			snprintf(why, n, "no such tool (d0calc, gapref, trainsim, "
			    "metrics) before the dot");
			return -1;
		}
		c->opt = dot + 1;
	}
	if (in_words(reserved, c->opt)) {
		snprintf(why, n, "an option no case may set");
		return -1;
	}
	for (t = 0; t < SWEEP_NTOOLS; t++)
		if ((want < 0 || t == want) && (o = tool_option(tl, t, c->opt))) {
			c->tools |= 1 << t;
			c->flag = o->flag;
		}
	if (c->tools == 0) {
		if (want >= 0)
			snprintf(why, n, "not an option of %s", sweep_tool_name[want]);
		else
			snprintf(why, n, "not an option of d0calc, gapref, "
			    "trainsim or metrics");
		return -1;
	}
	for (i = 0; want < 0 && i < sizeof(unqualified) / sizeof(unqualified[0]); i++)
		if (strcmp(unqualified[i].opt, c->opt) == 0)
			c->tools &= unqualified[i].tools;
	c->is_seed = strcmp(c->opt, "seed") == 0;
	c->is_d0 = strcmp(c->opt, "d0") == 0;
	return 0;
}

int
sweep_flag_value(const char *v)
{
	static const char *const yes[] = { "1", "yes", "true", NULL };
	static const char *const no[] = { "0", "no", "false", "", NULL };

	if (in_words(yes, v))
		return 1;
	if (in_words(no, v))
		return 0;
	return -1;
}

/* ---- tables ---- */

static int
table_header(struct csvin *in, struct sweep_table *t)
{
	int c;

	t->ncols = csvin_ncols(in);
	if ((t->name = strdup(csvin_name(in))) == NULL ||
	    (t->colname = calloc((size_t)t->ncols, sizeof(char *))) == NULL)
		return -1;
	for (c = 0; c < t->ncols; c++)
		if ((t->colname[c] = strdup(csvin_colname(in, c))) == NULL)
			return -1;
	return 0;
}

/* The current row of IN as the next row of T: 0, -1 (memory), 1 (CHECK). */
static int
table_row(struct csvin *in, struct sweep_table *t, sweep_field_check check,
    void *ctx)
{
	size_t cap = t->cap;
	char **row;
	int c;

	if (strbuf_grow(&t->val, &t->cap, t->nrows + 1, sizeof(*t->val)) != 0 ||
	    strbuf_grow(&t->line, &cap, t->nrows + 1, sizeof(*t->line)) != 0)
		return -1;
	if ((row = calloc((size_t)t->ncols, sizeof(char *))) == NULL)
		return -1;
	t->val[t->nrows] = row;
	t->line[t->nrows++] = csvin_line(in);
	for (c = 0; c < t->ncols; c++) {
		if (check != NULL && check(ctx, in, c) != 0)
			return 1;
		if ((row[c] = strdup(csvin_field(in, c))) == NULL)
			return -1;
	}
	return 0;
}

int
sweep_table_read(const char *path, struct sweep_table *t,
    sweep_field_check check, void *ctx, const char *empty, char *msg,
    size_t msglen)
{
	char err[CSVIO_ERRLEN];
	struct csvin *in;
	int r, rc = 0;

	memset(t, 0, sizeof(*t));
	if ((in = csvin_open(path, err, sizeof(err))) == NULL) {
		snprintf(msg, msglen, "%s", err);
		return SWEEP_DATA;
	}
	if (csvin_read_header(in) != 0)
		rc = 1;
	else if (table_header(in, t) != 0)
		rc = -1;
	else if (check != NULL && check(ctx, in, -1) != 0)
		rc = 1;
	while (rc == 0 && (r = csvin_next(in)) != 0)
		rc = r < 0 ? 1 : table_row(in, t, check, ctx);
	if (rc == 0 && t->nrows == 0)
		rc = csvin_fail(in, -1, empty) ? 1 : 1;
	if (rc != 0)
		snprintf(msg, msglen, "%s", rc < 0 ? "out of memory" : csvin_error(in));
	csvin_close(in);
	return rc ? SWEEP_DATA : SWEEP_OK;
}

void
sweep_table_free(struct sweep_table *t)
{
	size_t r;
	int c;

	for (r = 0; r < t->nrows; r++) {
		for (c = 0; t->val[r] && c < t->ncols; c++)
			free(t->val[r][c]);
		free(t->val[r]);
	}
	for (c = 0; t->colname && c < t->ncols; c++)
		free(t->colname[c]);
	free(t->colname);
	free(t->val);
	free(t->line);
	free(t->name);
	memset(t, 0, sizeof(*t));
}

/* ---- the cases ---- */

struct cases_ctx {
	const struct sweep_tools *tl;
	struct sweep_cases *cs;
	char why[SWEEP_MSGLEN];
};

/* Maps the columns at the first row, then checks each field. */
static int
check_case_field(void *vctx, struct csvin *in, int c)
{
	struct cases_ctx *x = vctx;
	struct sweep_cases *cs = x->cs;
	const char *v = c < 0 ? "" : csvin_field(in, c);
	char reason[CSVIO_ERRLEN];
	int k;

	if (c < 0) {
		if ((cs->col = calloc((size_t)csvin_ncols(in), sizeof(*cs->col))) == NULL)
			return csvin_fail(in, -1, "out of memory");
		for (k = 0; k < csvin_ncols(in); k++)
			if (sweep_map_column(x->tl, cs->t.colname[k], &cs->col[k],
			    reason, sizeof(reason)) != 0) {
				snprintf(x->why, sizeof(x->why), "%s:1: %s: %s: '%s'",
				    cs->t.name, cs->t.colname[k], reason,
				    cs->t.colname[k]);
				return -1;
			}
		return 0;
	}
	if (cs->col[c].flag && sweep_flag_value(v) < 0)
		return csvin_fail(in, c, "a flag takes yes or no (1 or 0)");
	if (strcmp(v, "|") == 0)
		return csvin_fail(in, c, "reserved as the stage separator");
	return 0;
}

int
sweep_cases_read(const struct sweep_tools *tl, const char *path,
    struct sweep_cases *cs, char *msg, size_t msglen)
{
	struct cases_ctx x = { .tl = tl, .cs = cs };
	int rc;

	memset(cs, 0, sizeof(*cs));
	x.why[0] = '\0';
	rc = sweep_table_read(path, &cs->t, check_case_field, &x,
	    "no cases (a header and no rows)", msg, msglen);
	if (rc != SWEEP_OK && x.why[0] != '\0')
		snprintf(msg, msglen, "%s", x.why);
	return rc;
}

void
sweep_cases_free(struct sweep_cases *cs)
{
	free(cs->col);
	sweep_table_free(&cs->t);
	memset(cs, 0, sizeof(*cs));
}

/* The column of CS that passes option OPT to tool T (the first one), or -1. */
static int
column_of(const struct sweep_cases *cs, int t, const char *opt)
{
	int c;

	for (c = 0; c < cs->t.ncols; c++)
		if ((cs->col[c].tools & (1 << t)) && strcmp(cs->col[c].opt, opt) == 0)
			return c;
	return -1;
}

/* Row R uses d0calc unless its d0 column has a value. */
static int
row_uses_d0calc(const struct sweep_cases *cs, size_t r)
{
	int c;

	for (c = 0; c < cs->t.ncols; c++)
		if (cs->col[c].is_d0 && cs->t.val[r][c][0] != '\0')
			return 0;
	return 1;
}

const char *
sweep_case_value(const struct sweep_cases *cs, size_t r, int t, const char *opt)
{
	int c = column_of(cs, t, opt);

	if (c < 0 || (t == SWEEP_D0CALC && !row_uses_d0calc(cs, r)))
		return NULL;
	return cs->t.val[r][c];
}

/* Appends tool T's options of row R to L. */
static void
row_args(const struct sweep_cases *cs, size_t r, int t, struct strlist *l)
{
	char opt[80];
	int c;

	for (c = 0; c < cs->t.ncols; c++) {
		const struct sweep_column *col = &cs->col[c];
		const char *v = cs->t.val[r][c];

		if (!(col->tools & (1 << t)) || v[0] == '\0')
			continue;
		if (t == SWEEP_D0CALC && !row_uses_d0calc(cs, r))
			continue;
		if (col->flag && sweep_flag_value(v) == 0)
			continue;
		snprintf(opt, sizeof(opt), "--%s", col->opt);
		strlist_add(l, opt);
		if (!col->flag)
			strlist_add(l, v);
	}
}

/* The value a tool echoes in its complaint: the last '...' of P. */
static int
echoed_value(const char *p, const char **v, size_t *vl)
{
	const char *end, *q;

	if ((end = strrchr(p, '\'')) == NULL || end == p)
		return -1;
	for (q = end - 1; q > p && *q != '\''; q--)
		;
	if (*q != '\'')
		return -1;
	*v = q + 1;
	*vl = (size_t)(end - q - 1);
	return 0;
}

/* Translates LINE of tool T; see sweep_translate. */
static int
translate_tool(const struct sweep_cases *cs, const char *line, int t,
    size_t row, char *out, size_t n)
{
	size_t len = strlen(sweep_tool_name[t]), k, vl, r;
	const char *p = line, *v;
	char opt[64];
	int c;

	if (strncmp(p, sweep_tool_name[t], len) != 0 ||
	    strncmp(p + len, ": --", 4) != 0)
		return 0;
	p += len + 4;
	for (k = 0; p[k] && p[k] != ':' && p[k] != ' ' && k < sizeof(opt) - 1; k++)
		opt[k] = p[k];
	opt[k] = '\0';
	if (p[k] != ':' || (c = column_of(cs, t, opt)) < 0)
		return 0;
	p += k + 2;
	if (echoed_value(p, &v, &vl) != 0)
		return 0;
	for (r = row == (size_t)-1 ? 0 : row; r < cs->t.nrows; r++) {
		if (strlen(cs->t.val[r][c]) == vl && strncmp(cs->t.val[r][c], v, vl) == 0)
			break;
		if (row != (size_t)-1)
			return 0;
	}
	if (r == cs->t.nrows)
		return 0;
	snprintf(out, n, "%s:%ld: %s: %s", cs->t.name, cs->t.line[r],
	    cs->col[c].header, p);
	return 1;
}

int
sweep_translate(const struct sweep_cases *cs, const char *line, size_t row,
    char *out, size_t n)
{
	int t;

	for (t = 0; t < SWEEP_NTOOLS; t++)
		if (translate_tool(cs, line, t, row, out, n))
			return 1;
	return 0;
}

static int
cmp_str(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Runs "tool --opt v[i] ... --version" for the values from *I on, at
 * most MAX of them. */
static int
check_batch(const struct sweep_cases *cs, int t, const char *opt,
    const char **v, size_t nv, size_t *i, size_t max, char *msg,
    size_t msglen)
{
	char line[CSVIO_ERRLEN];
	struct strlist l = { 0 };
	struct strbuf eb = { 0 };
	int st, rc = SWEEP_OK;

	strlist_add(&l, sweep_tool_name[t]);
	for (; *i < nv && l.n < 2 * max + 1; (*i)++) {
		if (*i > 0 && strcmp(v[*i], v[*i - 1]) == 0)
			continue;
		strlist_add(&l, opt);
		strlist_add(&l, v[*i]);
	}
	strlist_add(&l, "--version");
	if (l.nomem) {
		snprintf(msg, msglen, "out of memory");
		rc = SWEEP_DATA;
	} else if ((st = sweep_capture(l.v, NULL, &eb)) == -1) {
		snprintf(msg, msglen, "cannot run %s: %s", l.v[0], strerror(errno));
		rc = SWEEP_DATA;
	} else if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
		sweep_message_line(strbuf_text(&eb), line, sizeof(line));
		if (!sweep_translate(cs, line, (size_t)-1, msg, msglen))
			snprintf(msg, msglen, "%s: %s", cs->t.name, line);
		rc = SWEEP_DATA;
	}
	strbuf_free(&eb);
	strlist_free(&l);
	return rc;
}

/* Checks the values of column C with every tool it goes to. */
static int
check_column(const struct sweep_cases *cs, int c, const char **v, char *msg,
    size_t msglen)
{
	char opt[80];
	size_t r, i, nv;
	int t, rc = SWEEP_OK;

	for (r = nv = 0; r < cs->t.nrows; r++)
		if (cs->t.val[r][c][0] != '\0')
			v[nv++] = cs->t.val[r][c];
	qsort(v, nv, sizeof(*v), cmp_str);
	snprintf(opt, sizeof(opt), "--%s", cs->col[c].opt);
	/* Many values a call; a refused batch again one value a call, for
	 * an option a tool takes once a run (--leader-brake): then a value
	 * is refused only on its own. */
	for (t = 0; t < SWEEP_NTOOLS && rc == SWEEP_OK; t++) {
		if (!(cs->col[c].tools & (1 << t)))
			continue;
		for (i = 0; i < nv && rc == SWEEP_OK; ) {
			size_t from = i, end;

			rc = check_batch(cs, t, opt, v, nv, &i, ARGS_PER_CHECK / 2,
			    msg, msglen);
			if (rc == SWEEP_OK)
				continue;
			end = i;
			i = from;
			rc = SWEEP_OK;
			while (i < end && rc == SWEEP_OK)
				rc = check_batch(cs, t, opt, v, nv, &i, 1, msg, msglen);
		}
	}
	return rc;
}

int
sweep_check_values(const struct sweep_cases *cs, char *msg, size_t msglen)
{
	const char **v;
	int c, rc = SWEEP_OK;

	if ((v = malloc(cs->t.nrows * sizeof(*v))) == NULL) {
		snprintf(msg, msglen, "out of memory");
		return SWEEP_DATA;
	}
	for (c = 0; c < cs->t.ncols && rc == SWEEP_OK; c++)
		if (!cs->col[c].flag)
			rc = check_column(cs, c, v, msg, msglen);
	free(v);
	return rc;
}

/* ---- job lines ---- */

/* Appends S to B quoted for sh when it needs to be. */
static void
shell_word(struct strbuf *b, const char *s)
{
	const char *p;

	for (p = s; *p; p++)
		if (!isalnum((unsigned char)*p) && !strchr("_./=:,+-%@", *p))
			break;
	if (*s && !*p) {
		strbuf_str(b, s);
		return;
	}
	strbuf_str(b, "'");
	for (p = s; *p; p++) {
		if (*p == '\'')
			strbuf_str(b, "'\\''");
		else
			strbuf_add(b, p, 1);
	}
	strbuf_str(b, "'");
}

/* "dcsweep run d0calc ... '|' gapref ... '|' ...": the job of row R. */
static int
job_line(const struct sweep_cases *cs, size_t r, struct strbuf *jobs)
{
	struct strlist l = { 0 };
	int t, d0calc = row_uses_d0calc(cs, r), first;
	size_t i;

	first = d0calc ? SWEEP_D0CALC : SWEEP_GAPREF;
	for (t = first; t < SWEEP_NTOOLS; t++) {
		if (t != first)
			strlist_add(&l, "|");
		strlist_add(&l, sweep_tool_name[t]);
		if (t == SWEEP_GAPREF && d0calc) {
			strlist_add(&l, "--d0");
			strlist_add(&l, "-");
		}
		row_args(cs, r, t, &l);
	}
	strbuf_str(jobs, "dcsweep run");
	for (i = 0; i < l.n; i++) {
		strbuf_str(jobs, " ");
		shell_word(jobs, l.v[i]);
	}
	strbuf_str(jobs, "\n");
	i = l.nomem;
	strlist_free(&l);
	return i ? -1 : 0;
}

int
sweep_job_lines(const struct sweep_cases *cs, struct strbuf *jobs)
{
	size_t r;

	for (r = 0; r < cs->t.nrows; r++)
		if (job_line(cs, r, jobs) != 0)
			return -1;
	return jobs->nomem ? -1 : 0;
}
