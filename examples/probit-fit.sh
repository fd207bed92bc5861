#!/bin/sh
# Fits P(impact) = Q((RG - mu)/sigma) to the counts of a sweep over RG@DI
# (maximum likelihood probit; Q the standard normal tail), one fit a
# shape and process.  mu is the offset at which half the releases touch
# again, sigma the spread of the faces' closest approach; the RG@DI that
# leaves a share P is mu + sigma*Q^-1(P) (3.09 sigma: 1e-3).
#
# Input: dcsweep summary's CSV (columns shape, process, rg in m, and the
# probability column's n and gt0 counts, default impacts; COL=NAME for
# another).  BY=COLUMN,... fits each group of those columns apart too
# (BY=its-std: one fit a shape, process and sensor std).
# Output: shape,process,points,n,mu_mm,mu_lo_mm,mu_hi_mm,sigma_mm,
# sigma_lo_mm,sigma_hi_mm,loglik, and with BY a last column by
# (COLUMN=value ..., space-separated); the intervals are the profile
# likelihood's 95 % (log-likelihood 1.92 below its maximum, chi-square
# with one degree of freedom), from a grid (a step below 0.5 % of each
# interval's width).
#
#   dcsweep summary -c impacts rows.csv | sh examples/probit-fit.sh
#
# POSIX sh and awk; no other dependency.
#
# Usage: sh examples/probit-fit.sh [summary.csv]   (default: standard input)
set -eu
exec awk -v col="${COL:-impacts}" -v by="${BY:-}" '
# erfc(x), fractional error below 1.2e-7 (Chebyshev fit, W. H. Press et
# al., Numerical Recipes, erfcc).
function erfc(x,    z, t, r, i, a) {
	split("-1.26551223 1.00002368 0.37409196 0.09678418 -0.18628806 " \
	    "0.27886807 -1.13520398 1.48851587 -0.82215223 0.17087277", a, " ")
	z = x < 0 ? -x : x
	t = 1 / (1 + 0.5 * z)
	r = 0
	for (i = 10; i >= 1; i--)
		r = a[i] + t * r
	r = t * exp(-z * z + r)
	return x >= 0 ? r : 2 - r
}

# The log-likelihood of group G at (MU, SIGMA), both in m.
function loglik(g, mu, sigma,    i, z, p, q, s) {
	s = 0
	for (i = 1; i <= np[g]; i++) {
		z = (x[g, i] - mu) / sigma / sqrt(2)
		p = 0.5 * erfc(z)          # Q: P(impact)
		q = 0.5 * erfc(-z)         # 1 - Q
		if (k[g, i] > 0)
			s += k[g, i] * (p > 0 ? log(p) : -1e300)
		if (n[g, i] - k[g, i] > 0)
			s += (n[g, i] - k[g, i]) * (q > 0 ? log(q) : -1e300)
	}
	return s
}

# One grid over [M0, M1] x [ln S0, ln S1] (NG points each): sets best
# and the profile bounds (mlo..mhi, slo..shi) of the points within 1.92
# of the maximum on the grid.
function grid(g, m0, m1, s0, s1,    i, j, mu, ls, l, ll, lmax) {
	lmax = -1e308
	for (i = 0; i < NG; i++)
		for (j = 0; j < NG; j++) {
			mu = m0 + (m1 - m0) * i / (NG - 1)
			ls = log(s0) + (log(s1) - log(s0)) * j / (NG - 1)
			l = loglik(g, mu, exp(ls))
			L[i, j] = l
			if (l > lmax) {
				lmax = l; bm = mu; bs = exp(ls)
			}
		}
	mlo = m1; mhi = m0; slo = s1; shi = s0
	for (i = 0; i < NG; i++)
		for (j = 0; j < NG; j++) {
			if (L[i, j] < lmax - 1.92)
				continue
			mu = m0 + (m1 - m0) * i / (NG - 1)
			ll = exp(log(s0) + (log(s1) - log(s0)) * j / (NG - 1))
			if (mu < mlo) mlo = mu
			if (mu > mhi) mhi = mu
			if (ll < slo) slo = ll
			if (ll > shi) shi = ll
		}
	best = lmax
}

BEGIN {
	FS = ","
	if (col == "")
		col = "impacts"
	NG = 201
}

NR == 1 {
	for (i = 1; i <= NF; i++)
		c[$i] = i
	if (!("rg" in c) || !((col "_n") in c) || !((col "_gt0") in c)) {
		print "probit-fit.sh: need the columns rg, " col "_n, " col "_gt0" > "/dev/stderr"
		bad = 1
		exit 1
	}
	nby = by == "" ? 0 : split(by, bycol, ",")
	for (i = 1; i <= nby; i++)
		if (!(bycol[i] in c)) {
			print "probit-fit.sh: BY: no column " bycol[i] > "/dev/stderr"
			bad = 1
			exit 1
		}
	next
}

{
	g = ("shape" in c ? $c["shape"] : "") "," ("process" in c ? $c["process"] : "")
	for (i = 1; i <= nby; i++)
		g = g SUBSEP bycol[i] "=" $c[bycol[i]]
	if (!(g in np)) {
		np[g] = 0
		order[++ngroups] = g
	}
	i = ++np[g]
	x[g, i] = $c["rg"] + 0
	n[g, i] = $c[col "_n"] + 0
	k[g, i] = $c[col "_gt0"] + 0
	tot[g] += n[g, i]
}

END {
	if (bad)
		exit 1
	print "shape,process,points,n,mu_mm,mu_lo_mm,mu_hi_mm,sigma_mm,sigma_lo_mm,sigma_hi_mm,loglik" (nby ? ",by" : "")
	for (o = 1; o <= ngroups; o++) {
		g = order[o]
		xmin = xmax = x[g, 1]
		for (i = 2; i <= np[g]; i++) {
			if (x[g, i] < xmin) xmin = x[g, i]
			if (x[g, i] > xmax) xmax = x[g, i]
		}
		w = xmax - xmin > 0 ? xmax - xmin : 1e-3
		# Coarse, then on the region within 1.92, widened by a fifth
		# and a step of the last grid (so that a region cut by the
		# edge of the grid grows), four times.
		m0 = xmin - 5 * w; m1 = xmax + 5 * w; s0 = w / 1000; s1 = 10 * w
		grid(g, m0, m1, s0, s1)
		for (r = 0; r < 4; r++) {
			dm = mhi - mlo + (m1 - m0) / (NG - 1)
			ds = (shi / slo) * exp((log(s1) - log(s0)) / (NG - 1))
			m0 = mlo - 0.2 * dm - (m1 - m0) / (NG - 1)
			m1 = mhi + 0.2 * dm + (m1 - m0) / (NG - 1)
			s0 = slo / ds^0.2; s1 = shi * ds^0.2
			grid(g, m0, m1, s0, s1)
		}
		split(g, gv, SUBSEP)
		b = ""
		for (i = 1; i <= nby; i++)
			b = b (i > 1 ? " " : "") gv[i + 1]
		printf "%s,%d,%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f%s\n", gv[1], np[g],
		    tot[g], bm * 1e3, mlo * 1e3, mhi * 1e3, bs * 1e3, slo * 1e3,
		    shi * 1e3, best, nby ? "," b : ""
	}
}
' "$@"
