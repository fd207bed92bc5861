/* traincheck: the plausibility of a state after a step (train_check, train.h). */
#include "train_impl.h"

#define CHECK(cond, ...) do { if (!(cond)) { snprintf(err, errlen, __VA_ARGS__); return -1; } } while (0)

/* 1 when the N entries of Y are all finite (x - x is 0 only for those). */
static VEC_CLONES int
states_finite(const double *y, size_t n)
{
	double bad = 0.0;
	size_t j;

	SIMD_SUM(bad)
	for (j = 0; j < n; j++)
		bad += y[j] - y[j] == 0.0 ? 0.0 : 1.0;
	return bad == 0.0;
}

/* train_check's bounds of a diverged 2D state (its messages spell them). */
#define CHECK_Z_M 0.05
#define CHECK_TH_RAD 0.05
#define CHECK_CREEPAGE 0.5
/* train_check's bound on a car's speed, m/s (540 km/h) */
#define CHECK_V_MPS 150.0

/*
 * The 2D bodies' checks of train_check at once, as vector loops (every
 * step runs them): 1 when every body passes, else 0 and train_check
 * looks body by body for the message.  The same comparisons.
 */
static VEC_CLONES int
bodies_plausible(const struct train *tr, const double *y)
{
	const size_t n = (size_t)tr->n;
	const double *bz = y + tr->o_bz, *bth = y + tr->o_bth, *fz = y + tr->o_fz;
	const double *fth = y + tr->o_fth, *wz = y + tr->o_wz, *om = y + tr->o_om;
	const double *vw = y + tr->o_v + tr->o_wx;
	double bad = 0.0;
	size_t i;

	SIMD_SUM(bad)
	for (i = 0; i < n; i++)
		bad += fabs(bz[i]) < CHECK_Z_M && fabs(bth[i]) < CHECK_TH_RAD ? 0.0 : 1.0;
	SIMD_SUM(bad)
	for (i = 0; i < 2 * n; i++)
		bad += fabs(fz[i]) < CHECK_Z_M && fabs(fth[i]) < CHECK_TH_RAD ? 0.0 : 1.0;
	SIMD_SUM(bad)
	for (i = 0; i < 4 * n; i++)
		bad += fabs(wz[i]) < CHECK_Z_M &&
		    fabs((om[i] * tr->r[i] - vw[i]) /
		    (tr->brakes_on ? fmax(vw[i], TRAIN_VMIN_MPS) : vw[i])) < CHECK_CREEPAGE ?
		    0.0 : 1.0;
	return bad == 0.0;
}

/*
 * Names state entry J of the 2D layout (train.h) as "car C: QUANTITY",
 * for messages.
 */
static void
state_entry_name(const struct train *tr, size_t j, char *buf, size_t len)
{
	static const char *const pos[] = { "body x_m", "body z_m", "body pitch_rad" };
	static const char *const fpos[] = { "frame x_m", "frame z_m", "frame pitch_rad" };
	static const char *const wpos[] = { "wheelset x_m", "wheelset z_m" };
	size_t n = (size_t)tr->n, k = j, vel = 0;

	if (tr->brakes_on && j >= tr->o_fb) {
		snprintf(buf, len, "train %zu: applied friction brake force_N", j - tr->o_fb + 1);
		return;
	}
	if (j >= tr->o_fa) {
		snprintf(buf, len, "train %zu: applied T/B force_N", j - tr->o_fa + 1);
		return;
	}
	if (j >= tr->o_om) {
		k = j - tr->o_om;
		snprintf(buf, len, "car %zu: wheelset %zu spin_radps", k / 4 + 1, k % 4 + 1);
		return;
	}
	if (j >= tr->o_v) {
		k = j - tr->o_v;
		vel = 1;
	}
	if (k < 3 * n)
		snprintf(buf, len, "car %zu: %s%s", k % n + 1, pos[k / n], vel ? " rate" : "");
	else if (k < 9 * n) {
		k -= 3 * n;
		snprintf(buf, len, "car %zu: %s %s%s", (k % (2 * n)) / 2 + 1,
		    k % 2 ? "rear" : "front", fpos[k / (2 * n)], vel ? " rate" : "");
	} else {
		k -= 9 * n;
		snprintf(buf, len, "car %zu: wheelset %zu %s%s", (k % (4 * n)) / 4 + 1,
		    k % 4 + 1, wpos[k / (4 * n) < 2 ? k / (4 * n) : 1], vel ? " rate" : "");
	}
}

static int bodies_check(const struct train *tr, const double *y, char *err,
    size_t errlen);

int
train_check(const struct train *tr, const double *y, char *err, size_t errlen)
{
	int n = tr->n, i;
	double xlo = track_start_m(tr->track), xhi = track_end_m(tr->track), vlo;
	size_t j;

	if (!states_finite(y, tr->dim)) {
		for (j = 0; j < tr->dim && isfinite(y[j]); j++)
			;
		if (tr->model == TRAIN_MODEL_LUMPED)
			CHECK(j >= tr->o_fa, "car %d: %s not finite (the time step is too large "
			    "or the state diverged)", (int)(j % (size_t)n) + 1,
			    j < tr->o_v ? "x_m" : "v_mps");
		{
			char what[96];

			state_entry_name(tr, j, what, sizeof what);
			CHECK(0, "%s not finite (the time step is too large "
			    "or the state diverged)", what);
		}
	}
	/* A running train never goes backwards.  A braked one can: struck
	 * at rest, or dragged by a coupler as the two trains stop (the brake
	 * holds through its smooth sign, brakes.h, so a push moves a car at
	 * rest), at up to the impact's closing speed, itself below the
	 * forward bound.  With the brakes the bound is the forward one
	 * mirrored: it catches a diverged state, not the physics. */
	vlo = tr->brakes_on ? -CHECK_V_MPS : 0.0;
	for (i = 0; i < n; i++) {
		double x = car_x(tr, y, i), v = car_v(tr, y, i);

		CHECK(x - tr->half_len[i] >= xlo && x + tr->half_len[i] <= xhi,
		    "car %d: x_m = %.6g: off the track [%.6g, %.6g]", i + 1, x, xlo, xhi);
		CHECK(v > vlo && v < CHECK_V_MPS, "car %d: v_mps = %.6g: out of range "
		    "(%.6g, %.6g)",
		    i + 1, v, vlo, CHECK_V_MPS);
	}
	for (i = 0; i + 1 < n; i++) {
		double e = coupler_deflection(tr, y, i);

		CHECK(e > -0.3 && (e < 0.3 || (i == tr->end_coupler &&
		    tr->end_mode == TRAIN_COUPLER_COMPRESSION_ONLY)),
		    "coupler %d: deflection_m = %.6g: beyond 0.3 m (diverged)", i + 1, e);
	}
	if (tr->model != TRAIN_MODEL_2D || bodies_plausible(tr, y))
		return 0;
	return bodies_check(tr, y, err, errlen);
}

/*
 * The 2D bodies, one by one, after bodies_plausible found one out of its
 * range: -1 with the first body and quantity named.  (The rail is one
 * periodic profile defined at every position, irregularity.h: no check of
 * the train against its extent is needed.)
 */
static int
bodies_check(const struct train *tr, const double *y, char *err, size_t errlen)
{
	int n = tr->n, i, k;

	for (i = 0; i < n; i++) {
		const double lim_z = CHECK_Z_M, lim_th = CHECK_TH_RAD;

		CHECK(fabs(y[tr->o_bz + (size_t)i]) < lim_z, "car %d: body z_m = %.6g: "
		    "beyond 0.05 m (diverged)", i + 1, y[tr->o_bz + (size_t)i]);
		CHECK(fabs(y[tr->o_bth + (size_t)i]) < lim_th, "car %d: body pitch_rad = "
		    "%.6g: beyond 0.05 rad (diverged)", i + 1, y[tr->o_bth + (size_t)i]);
		for (k = 0; k < 2; k++) {
			size_t f = 2 * (size_t)i + (size_t)k;

			CHECK(fabs(y[tr->o_fz + f]) < lim_z, "car %d: bogie %d z_m = %.6g: "
			    "beyond 0.05 m (diverged)", i + 1, k + 1, y[tr->o_fz + f]);
			CHECK(fabs(y[tr->o_fth + f]) < lim_th, "car %d: bogie %d pitch_rad = "
			    "%.6g: beyond 0.05 rad (diverged)", i + 1, k + 1, y[tr->o_fth + f]);
		}
		for (k = 0; k < 4; k++) {
			size_t w = 4 * (size_t)i + (size_t)k;
			double vw = y[tr->o_v + tr->o_wx + w];
			/* the creep law's creepage, with brakes its floor below
			 * TRAIN_VMIN_MPS */
			double s = (y[tr->o_om + w] * tr->r[w] - vw) /
			    (tr->brakes_on ? fmax(vw, TRAIN_VMIN_MPS) : vw);

			CHECK(fabs(y[tr->o_wz + w]) < lim_z, "car %d: wheelset %d z_m = %.6g: "
			    "beyond 0.05 m (diverged)", i + 1, k + 1, y[tr->o_wz + w]);
			/* a braked wheel sliding: physics, but past what the
			 * model holds (train_wheel_slide, train.h) */
			CHECK(!tr->brakes_on || s > -CHECK_CREEPAGE, "car %d: wheelset %d "
			    "creepage = %.6g: the wheel slides under the brake beyond 0.5 "
			    "(the adhesion is below the brake's demand; the model has no "
			    "wheel-slide protection and no locked wheel)", i + 1, k + 1, s);
			CHECK(fabs(s) < CHECK_CREEPAGE, "car %d: wheelset %d creepage = %.6g: beyond "
			    "0.5 (diverged)", i + 1, k + 1, s);
		}
	}
	return 0;
}

double
train_wheel_slide(const struct train *tr, const double *y)
{
	const double *om = y + tr->o_om, *vw = y + tr->o_v + tr->o_wx;
	double worst = -HUGE_VAL;
	size_t w;

	if (tr->model != TRAIN_MODEL_2D)
		return NAN;
	for (w = 0; w < 4 * (size_t)tr->n; w++)
		worst = fmax(worst, (vw[w] - om[w] * tr->r[w]) /
		    fmax(vw[w], TRAIN_VMIN_MPS));
	return worst;
}
