/* params: defaults, parameter and consist files (see params.h). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvio.h"
#include "numfmt.h"
#include "params.h"

/* Value classes: the range every parameter of a class must lie in. */
enum { K_POS, K_NONNEG, K_RATIO, K_ANY };

struct key {
	const char *name;
	size_t off;             /* offset in struct model_params, or in struct vehicle_params */
	int kind;
	const char *unit;
	const char *source;
};

#define ASSUMED "assumed (doc/model.md)"
#define OURS    "assumed (trainsim)"
#define BRAKE   "assumed (doc/controller.md section 17)"
/* The traction rod: 0.9 m drives the car-body surge (doc/validation.md). */
#define LOW_ROD "assumed (doc/validation.md): a low traction rod"

#define VF(f) offsetof(struct vehicle_params, f)
static const struct key vehicle_keys[] = {
	{ "body_mass_kg", VF(body_mass_kg), K_POS, "kg", ASSUMED },
	{ "body_pitch_inertia_kgm2", VF(body_pitch_inertia_kgm2), K_POS, "kg m^2", ASSUMED },
	{ "frame_mass_kg", VF(frame_mass_kg), K_POS, "kg", ASSUMED },
	{ "frame_pitch_inertia_kgm2", VF(frame_pitch_inertia_kgm2), K_POS, "kg m^2", ASSUMED },
	{ "wheelset_mass_kg", VF(wheelset_mass_kg), K_POS, "kg", ASSUMED },
	{ "wheelset_spin_inertia_kgm2", VF(wheelset_spin_inertia_kgm2), K_POS, "kg m^2", ASSUMED },
	{ "wheel_radius_m", VF(wheel_radius_m), K_POS, "m", ASSUMED },
	{ "bogie_spacing_m", VF(bogie_spacing_m), K_POS, "m", ASSUMED },
	{ "wheelbase_m", VF(wheelbase_m), K_POS, "m", ASSUMED },
	{ "length_m", VF(length_m), K_POS, "m", ASSUMED },
	{ "body_cog_height_m", VF(body_cog_height_m), K_POS, "m", ASSUMED },
	{ "frame_cog_height_m", VF(frame_cog_height_m), K_POS, "m", ASSUMED },
	{ "coupler_height_m", VF(coupler_height_m), K_POS, "m", ASSUMED },
	{ "secondary_long_height_m", VF(secondary_long_height_m), K_POS, "m", LOW_ROD },
	{ "primary_height_m", VF(primary_height_m), K_POS, "m", ASSUMED },
	{ "primary_vert_k_Npm", VF(primary_vert_k_Npm), K_POS, "N/m", ASSUMED },
	{ "primary_vert_c_Nspm", VF(primary_vert_c_Nspm), K_NONNEG, "N s/m", ASSUMED },
	{ "primary_long_k_Npm", VF(primary_long_k_Npm), K_POS, "N/m", ASSUMED },
	{ "primary_long_c_Nspm", VF(primary_long_c_Nspm), K_NONNEG, "N s/m", ASSUMED },
	{ "secondary_vert_k_Npm", VF(secondary_vert_k_Npm), K_POS, "N/m", ASSUMED },
	{ "secondary_vert_c_Nspm", VF(secondary_vert_c_Nspm), K_NONNEG, "N s/m", ASSUMED },
	{ "secondary_long_k_Npm", VF(secondary_long_k_Npm), K_POS, "N/m", ASSUMED },
	{ "secondary_long_c_Nspm", VF(secondary_long_c_Nspm), K_NONNEG, "N s/m", ASSUMED },
	{ "traction_fmax_N", VF(tb.traction_fmax_N), K_NONNEG, "N", ASSUMED },
	{ "traction_power_W", VF(tb.traction_power_W), K_NONNEG, "W", ASSUMED },
	{ "brake_fmax_N", VF(tb.brake_fmax_N), K_NONNEG, "N", ASSUMED },
	{ "brake_power_W", VF(tb.brake_power_W), K_NONNEG, "W", ASSUMED },
	{ "brake_fade_mps", VF(tb.brake_fade_mps), K_POS, "m/s", ASSUMED },
};
#undef VF

#define MF(f) offsetof(struct model_params, f)
static const struct key model_keys[] = {
	{ "wheelrail.hertz_c_Npm1.5", MF(wr.hertz_c), K_POS, "N/m^1.5 per wheel", ASSUMED },
	{ "wheelrail.polach_ka", MF(wr.polach_ka), K_POS, "1", ASSUMED },
	{ "wheelrail.polach_ks", MF(wr.polach_ks), K_POS, "1", ASSUMED },
	{ "wheelrail.mu0", MF(wr.mu0), K_POS, "1", ASSUMED },
	{ "wheelrail.mu_a", MF(wr.mu_a), K_RATIO, "1", ASSUMED },
	{ "wheelrail.mu_b_spm", MF(wr.mu_b_spm), K_NONNEG, "s/m", ASSUMED },
	{ "wheelrail.shear_modulus_Pa", MF(wr.shear_modulus_pa), K_POS, "Pa", ASSUMED },
	{ "wheelrail.kalker_c11", MF(wr.kalker_c11), K_POS, "1", ASSUMED },
	{ "wheelrail.semi_a_m", MF(wr.semi_a_m), K_POS, "m at q_ref", ASSUMED },
	{ "wheelrail.semi_b_m", MF(wr.semi_b_m), K_POS, "m at q_ref", ASSUMED },
	{ "wheelrail.q_ref_N", MF(wr.q_ref_n), K_POS, "N per wheel", ASSUMED },
	{ "draftgear.step_m", MF(dg.step_m), K_POS, "m", ASSUMED },
	{ "draftgear.load_1_N", MF(dg.load_N[1]), K_POS, "N at 1 step", ASSUMED },
	{ "draftgear.load_2_N", MF(dg.load_N[2]), K_POS, "N at 2 steps", ASSUMED },
	{ "draftgear.load_3_N", MF(dg.load_N[3]), K_POS, "N at 3 steps", ASSUMED },
	{ "draftgear.load_4_N", MF(dg.load_N[4]), K_POS, "N at 4 steps", ASSUMED },
	{ "draftgear.load_5_N", MF(dg.load_N[5]), K_POS, "N at 5 steps", ASSUMED },
	{ "draftgear.unload_ratio", MF(dg.unload_ratio), K_RATIO, "1", ASSUMED },
	{ "draftgear.stop_k_Npm", MF(dg.stop_k_Npm), K_POS, "N/m", ASSUMED },
	{ "draftgear.damping_Nspm", MF(dg.damping_Nspm), K_NONNEG, "N s/m", ASSUMED },
	{ "draftgear.blend_mps", MF(dg.blend_mps), K_POS, "m/s", OURS },
	{ "resistance.davis_a_Npkg", MF(res.davis_a_Npkg), K_NONNEG, "N/kg", ASSUMED },
	{ "resistance.davis_b_Nspmkg", MF(res.davis_b_Nspmkg), K_NONNEG, "N s/(m kg)", ASSUMED },
	{ "irregularity.psd_k", MF(irr.psd_k), K_POS, "1", "standard (FRA class 6)" },
	{ "irregularity.psd_av_cm2radpm", MF(irr.psd_av_cm2radpm), K_POS, "cm^2 rad/m", "standard (FRA class 6)" },
	{ "irregularity.psd_omegac_radpm", MF(irr.psd_omegac_radpm), K_POS, "rad/m", "standard (FRA class 6)" },
	{ "irregularity.lambda_min_m", MF(irr.lambda_min_m), K_POS, "m", ASSUMED },
	{ "irregularity.lambda_max_m", MF(irr.lambda_max_m), K_POS, "m", ASSUMED },
	{ "irregularity.step_m", MF(irr.step_m), K_POS, "m", OURS },
	{ "ato.kp_1ps", MF(ato.kp_1ps), K_NONNEG, "(m/s^2)/(m/s)", OURS },
	{ "ato.ki_1ps2", MF(ato.ki_1ps2), K_NONNEG, "(m/s^2)/m", OURS },
	{ "ato.kd", MF(ato.kd), K_NONNEG, "(m/s^2)/(m/s^2)", OURS },
	{ "ato.acc_max_mps2", MF(ato.acc_max_mps2), K_POS, "m/s^2", "article (comfort limit)" },
	{ "ato.jerk_max_mps3", MF(ato.jerk_max_mps3), K_POS, "m/s^3", "article (comfort limit)" },
	{ "train.tb_lag_tau_s", MF(tb_lag_tau_s), K_POS, "s", ASSUMED },
	{ "brakes.emergency_mps2", MF(brakes.emergency_mps2), K_POS, "m/s^2", "d0calc's ab (doc/model.md section 2)" },
	{ "brakes.service_mps2", MF(brakes.service_mps2), K_POS, "m/s^2", "a full service brake (doc/controller.md section 17)" },
	{ "brakes.tau_s", MF(brakes.tau_s), K_POS, "s", BRAKE },
	{ "brakes.adhesion", MF(brakes.adhesion), K_RATIO, "1", "wet rail (doc/controller.md section 17)" },
	{ "brakes.v_band_mps", MF(brakes.v_band_mps), K_POS, "m/s", BRAKE },
	{ "brakes.fallback_level", MF(brakes.fallback_level), K_POS, "1", "emergency: d0's case (doc/safety.md)" },
	{ "train.control_period_s", MF(control_period_s), K_POS, "s", OURS },
	{ "train.g_mps2", MF(g_mps2), K_POS, "m/s^2", "standard" },
};
#undef MF

#define NVKEYS (sizeof vehicle_keys / sizeof vehicle_keys[0])
#define NMKEYS (sizeof model_keys / sizeof model_keys[0])

static const char *const type_names[PARAMS_NTYPES] = { "trailer", "motor" };

/* The two vehicle types of the defaults into a zeroed P: doc/model.md
 * section 4, the assumed surrogate passenger EMU. */
static void
default_vehicles(struct model_params *p)
{
	struct vehicle_params *t = &p->vehicle[PARAMS_TRAILER];
	struct vehicle_params *m = &p->vehicle[PARAMS_MOTOR];

	t->body_mass_kg = 32000.0;
	t->body_pitch_inertia_kgm2 = 1.97e6;
	t->frame_mass_kg = 2600.0;
	t->frame_pitch_inertia_kgm2 = 1.5e3;
	t->wheelset_mass_kg = 1800.0;
	t->wheelset_spin_inertia_kgm2 = 110.0;
	t->wheel_radius_m = 0.43;
	t->bogie_spacing_m = 17.5;
	t->wheelbase_m = 2.5;
	t->length_m = 24.0;
	t->body_cog_height_m = 1.8;
	t->frame_cog_height_m = 0.6;
	t->coupler_height_m = 1.0;
	/* A low traction rod, usual on EMU bogies; at 0.9 m (the first
	 * assumed value, data/vehicle-high-traction-rod.csv) bogie pitch
	 * drives the car-body surge to twice the article's accelerations. */
	t->secondary_long_height_m = 0.6;
	t->primary_height_m = 0.43;
	t->primary_vert_k_Npm = 2.4e6;
	t->primary_vert_c_Nspm = 1.2e4;
	t->primary_long_k_Npm = 3.0e7;
	t->primary_long_c_Nspm = 2.0e4;
	t->secondary_vert_k_Npm = 0.8e6;
	t->secondary_vert_c_Nspm = 4.0e4;
	t->secondary_long_k_Npm = 5.0e6;
	t->secondary_long_c_Nspm = 1.0e5;
	t->tb.brake_fade_mps = 8.0 / 3.6;
	*m = *t;
	m->frame_mass_kg = 3800.0;
	m->frame_pitch_inertia_kgm2 = 2.0e3;
	m->wheelset_mass_kg = 2100.0;
	m->wheelset_spin_inertia_kgm2 = 200.0;
	m->tb.traction_fmax_N = 88e3;
	m->tb.traction_power_W = 920e3;
	m->tb.brake_fmax_N = 96e3;
	m->tb.brake_power_W = 1100e3;
}

void
params_default(struct model_params *p)
{
	static const double load_N[DRAFTGEAR_NPOINTS] =
	    { 0.0, 30e3, 70e3, 130e3, 220e3, 350e3 };

	memset(p, 0, sizeof *p);
	default_vehicles(p);
	p->wr.hertz_c = 8.5e10;
	p->wr.polach_ka = 1.00;
	p->wr.polach_ks = 0.40;
	p->wr.mu0 = 0.55;
	p->wr.mu_a = 0.40;
	p->wr.mu_b_spm = 0.60;
	p->wr.shear_modulus_pa = 8.0e10;
	p->wr.kalker_c11 = 4.4;
	p->wr.semi_a_m = 5.8e-3;
	p->wr.semi_b_m = 4.4e-3;
	p->wr.q_ref_n = 55e3;

	p->dg.step_m = 0.010;
	memcpy(p->dg.load_N, load_N, sizeof load_N);
	p->dg.unload_ratio = 0.6;
	p->dg.stop_k_Npm = 2e8;
	p->dg.damping_Nspm = 2e4;
	p->dg.blend_mps = 0.01;

	p->res.davis_a_Npkg = 0.0059;
	p->res.davis_b_Nspmkg = 1.18e-4;

	/* FRA class 6 (doc/model.md section 5): k, Av and Omegac. */
	irregularity_set_fra_class(&p->irr, 6);
	p->irr.lambda_min_m = 1.0;
	p->irr.lambda_max_m = 50.0;
	p->irr.step_m = 0.05;

	p->ato.kp_1ps = 1.0;
	p->ato.ki_1ps2 = 0.2;
	p->ato.kd = 0.0;
	p->ato.acc_max_mps2 = 1.5;
	p->ato.jerk_max_mps3 = 0.9;

	p->tb_lag_tau_s = 0.3;
	brakes_params_default(&p->brakes);
	p->control_period_s = 0.01;
	p->g_mps2 = 9.81;
}

/*
 * "irregularity.fra_class" is not a value of its own: setting it sets the
 * PSD constants of that FRA class (irregularity.h), reading it gives the
 * class the constants are (0 for none).
 */
#define FRA_CLASS_KEY "irregularity.fra_class"
#define FRA_CLASS_WHY "must be an FRA class, a whole number 1 to 6"

/* Finds KEY: a pointer to its value and its table entry. */
static double *
params_lookup(struct model_params *p, const char *key, const struct key **kout)
{
	size_t i;
	int t;

	for (t = 0; t < PARAMS_NTYPES; t++) {
		size_t len = strlen(type_names[t]);

		if (strncmp(key, type_names[t], len) == 0 && key[len] == '.') {
			for (i = 0; i < NVKEYS; i++)
				if (strcmp(key + len + 1, vehicle_keys[i].name) == 0) {
					*kout = &vehicle_keys[i];
					return (double *)((char *)&p->vehicle[t] + vehicle_keys[i].off);
				}
			return NULL;
		}
	}
	for (i = 0; i < NMKEYS; i++)
		if (strcmp(key, model_keys[i].name) == 0) {
			*kout = &model_keys[i];
			return (double *)((char *)p + model_keys[i].off);
		}
	return NULL;
}

static const char *
kind_violation(int kind, double v)
{
	switch (kind) {
	case K_POS:
		return v > 0.0 ? NULL : "must be > 0";
	case K_NONNEG:
		return v >= 0.0 ? NULL : "must be >= 0";
	case K_RATIO:
		return v >= 0.0 && v <= 1.0 ? NULL : "must be in [0, 1]";
	default:
		return NULL;
	}
}

int
params_set(struct model_params *p, const char *key, double value, char *err,
    size_t errlen)
{
	const struct key *k = NULL;
	double *dst = params_lookup(p, key, &k);
	const char *why;

	if (strcmp(key, FRA_CLASS_KEY) == 0) {
		if (irregularity_set_fra_class(&p->irr, value) == 0)
			return 0;
		snprintf(err, errlen, "%s: %s", key, FRA_CLASS_WHY);
		return -1;
	}
	if (dst == NULL) {
		snprintf(err, errlen, "unknown parameter: '%s'", key);
		return -1;
	}
	if (!isfinite(value) || (why = kind_violation(k->kind, value)) != NULL) {
		snprintf(err, errlen, "%s: %s", key,
		    isfinite(value) ? why : "not finite");
		return -1;
	}
	*dst = value;
	return 0;
}

int
params_get(const struct model_params *p, const char *key, double *value)
{
	const struct key *k = NULL;
	double *src = params_lookup((struct model_params *)p, key, &k);

	if (strcmp(key, FRA_CLASS_KEY) == 0) {
		*value = irregularity_fra_class(&p->irr);
		return 0;
	}
	if (src == NULL)
		return -1;
	*value = *src;
	return 0;
}

int
params_read(struct model_params *p, const char *path, char *err, size_t errlen)
{
	struct csvin *in;
	int ck, cv, rc, status = -1;

	if ((in = csvin_open(path, err, errlen)) == NULL)
		return -1;
	if (csvin_read_header(in) < 0 || (ck = csvin_require(in, "parameter")) < 0 ||
	    (cv = csvin_require(in, "value")) < 0)
		goto fail;
	while ((rc = csvin_next(in)) == 1) {
		const char *key = csvin_field(in, ck);
		const struct key *k = NULL;
		double *dst, v;
		const char *why;

		if (csvin_empty(in, ck)) {
			csvin_fail(in, ck, "empty field");
			goto fail;
		}
		if (strcmp(key, FRA_CLASS_KEY) == 0) {
			if (csvin_number(in, cv, &v) < 0)
				goto fail;
			if (irregularity_set_fra_class(&p->irr, v) < 0) {
				csvin_fail(in, cv, FRA_CLASS_WHY);
				goto fail;
			}
			continue;
		}
		if ((dst = params_lookup(p, key, &k)) == NULL) {
			csvin_fail(in, ck, "unknown parameter");
			goto fail;
		}
		if (csvin_number(in, cv, &v) < 0)
			goto fail;
		if ((why = kind_violation(k->kind, v)) != NULL) {
			csvin_fail(in, cv, why);
			goto fail;
		}
		*dst = v;
	}
	if (rc < 0)
		goto fail;
	status = 0;
	goto out;
fail:
	snprintf(err, errlen, "%s", csvin_error(in));
out:
	csvin_close(in);
	return status;
}

int
params_check(const struct model_params *p, char *err, size_t errlen)
{
	const char *why = NULL;
	int t;

	if (draftgear_check(&p->dg, &why) < 0) {
		snprintf(err, errlen, "%s", why);
		return -1;
	}
	if (!(p->irr.lambda_min_m < p->irr.lambda_max_m)) {
		snprintf(err, errlen, "irregularity.lambda_min_m must be below lambda_max_m");
		return -1;
	}
	if (!(p->irr.step_m <= 0.25 * p->irr.lambda_min_m)) {
		snprintf(err, errlen, "irregularity.step_m must be at most lambda_min_m/4");
		return -1;
	}
	for (t = 0; t < PARAMS_NTYPES; t++) {
		const struct vehicle_params *v = &p->vehicle[t];

		if (!(v->bogie_spacing_m + v->wheelbase_m < v->length_m)) {
			snprintf(err, errlen, "%s: bogie spacing plus wheelbase must be "
			    "shorter than the car", type_names[t]);
			return -1;
		}
	}
	if ((why = brakes_params_check(&p->brakes)) != NULL) {
		snprintf(err, errlen, "brakes: %s", why);
		return -1;
	}
	if (p->vehicle[PARAMS_MOTOR].tb.traction_fmax_N <= 0.0) {
		snprintf(err, errlen, "motor.traction_fmax_N must be > 0");
		return -1;
	}
	return 0;
}

/*
 * One row; a value that differs from the default (a --set, a vehicle
 * file) says so in the source column, with the default it replaced, so
 * that a printed set never passes an edited value off as a default.
 */
static int
write_row(struct csvout *out, const char *prefix, const struct key *k, double v,
    double def, int fra_class)
{
	char name[128], source[96];

	snprintf(name, sizeof name, "%s%s", prefix, k->name);
	if (v == def)
		snprintf(source, sizeof source, "%s", k->source);
	else if (fra_class > 0)
		snprintf(source, sizeof source, "standard (FRA class %d; default %s)",
		    fra_class, numfmt_text(def).s);
	else
		snprintf(source, sizeof source, "changed (default %s)",
		    numfmt_text(def).s);
	if (csvout_str(out, name) < 0 || csvout_num(out, v) < 0 ||
	    csvout_str(out, k->unit) < 0 || csvout_str(out, source) < 0)
		return -1;
	return csvout_end_row(out);
}

#define FIELD(base, off) (*(const double *)((const char *)(base) + (off)))

int
params_write(const struct model_params *p, struct csvout *out)
{
	static const char *const head[] = { "parameter", "value", "unit", "source" };
	struct model_params def;
	size_t i;
	int t, fra;

	params_default(&def);
	if (csvout_header(out, head, 4) < 0)
		return -1;
	for (t = 0; t < PARAMS_NTYPES; t++) {
		char prefix[16];

		snprintf(prefix, sizeof prefix, "%s.", type_names[t]);
		for (i = 0; i < NVKEYS; i++)
			if (write_row(out, prefix, &vehicle_keys[i],
			    FIELD(&p->vehicle[t], vehicle_keys[i].off),
			    FIELD(&def.vehicle[t], vehicle_keys[i].off), 0) < 0)
				return -1;
	}
	/* The PSD constants of another FRA class say which class they are. */
	fra = irregularity_fra_class(&p->irr);
	for (i = 0; i < NMKEYS; i++)
		if (write_row(out, "", &model_keys[i], FIELD(p, model_keys[i].off),
		    FIELD(&def, model_keys[i].off),
		    strncmp(model_keys[i].name, "irregularity.psd_", 17) == 0 ? fra : 0) < 0)
			return -1;
	return 0;
}

/* ---- consists ---- */

static int
consist_alloc(struct consist *c, int n)
{
	c->n = n;
	c->type = calloc((size_t)n, sizeof *c->type);
	c->aero_Ns2pm2 = calloc((size_t)n, sizeof *c->aero_Ns2pm2);
	if (!c->type || !c->aero_Ns2pm2) {
		consist_free(c);
		return -1;
	}
	return 0;
}

void
consist_free(struct consist *c)
{
	free(c->type);
	free(c->aero_Ns2pm2);
	memset(c, 0, sizeof *c);
}

int
consist_default(struct consist *c)
{
	static const int types[6] = { PARAMS_TRAILER, PARAMS_MOTOR, PARAMS_MOTOR,
	    PARAMS_MOTOR, PARAMS_MOTOR, PARAMS_TRAILER };
	int i;

	if (consist_alloc(c, 6) < 0)
		return -1;
	for (i = 0; i < 6; i++) {
		c->type[i] = types[i];
		/* C = 6.0 N/(m/s)^2: half on the leading car, the rest spread. */
		c->aero_Ns2pm2[i] = i == 0 ? 3.0 : 3.0 / 5.0;
	}
	return 0;
}

int
consist_read(struct consist *c, const char *path, char *err, size_t errlen)
{
	struct csvin *in;
	int cc, ct, ca, rc, status = -1, cap = 16, n = 0;

	memset(c, 0, sizeof *c);
	if ((in = csvin_open(path, err, errlen)) == NULL)
		return -1;
	if (csvin_read_header(in) < 0 || (cc = csvin_require(in, "car")) < 0 ||
	    (ct = csvin_require(in, "type")) < 0 ||
	    (ca = csvin_require(in, "aero_Ns2pm2")) < 0)
		goto fail;
	if (consist_alloc(c, cap) < 0)
		goto nomem;
	while ((rc = csvin_next(in)) == 1) {
		double car, aero;
		const char *type = csvin_field(in, ct);
		int t;

		if (csvin_number(in, cc, &car) < 0)
			goto fail;
		if (car != n + 1) {
			csvin_fail(in, cc, "cars must be numbered 1, 2, ... in order");
			goto fail;
		}
		if (strcmp(type, "trailer") == 0)
			t = PARAMS_TRAILER;
		else if (strcmp(type, "motor") == 0)
			t = PARAMS_MOTOR;
		else {
			csvin_fail(in, ct, csvin_empty(in, ct) ? "empty field" :
			    "must be trailer or motor");
			goto fail;
		}
		if (csvin_number(in, ca, &aero) < 0)
			goto fail;
		if (aero < 0.0) {
			csvin_fail(in, ca, "must be >= 0");
			goto fail;
		}
		if (n == cap) {
			struct consist bigger;
			int i;

			if (consist_alloc(&bigger, cap * 2) < 0)
				goto nomem;
			for (i = 0; i < n; i++) {
				bigger.type[i] = c->type[i];
				bigger.aero_Ns2pm2[i] = c->aero_Ns2pm2[i];
			}
			consist_free(c);
			*c = bigger;
			cap *= 2;
		}
		c->type[n] = t;
		c->aero_Ns2pm2[n] = aero;
		n++;
	}
	if (rc < 0)
		goto fail;
	if (n == 0) {
		snprintf(err, errlen, "%s: no cars", csvin_name(in));
		goto out;
	}
	c->n = n;
	status = 0;
	goto out;
nomem:
	snprintf(err, errlen, "%s: out of memory", csvin_name(in));
	goto out;
fail:
	snprintf(err, errlen, "%s", csvin_error(in));
out:
	if (status < 0)
		consist_free(c);
	csvin_close(in);
	return status;
}

int
consist_repeat(struct consist *dst, const struct consist *src, int n)
{
	int i;

	if (consist_alloc(dst, n) < 0)
		return -1;
	for (i = 0; i < n; i++) {
		dst->type[i] = src->type[i % src->n];
		dst->aero_Ns2pm2[i] = src->aero_Ns2pm2[i % src->n];
	}
	return 0;
}

int
consist_lengthen(struct consist *dst, const struct consist *src, int n)
{
	int i;

	if (consist_repeat(dst, src, n) < 0)
		return -1;
	/* The repeated units run in the first one's wake: only the train's
	 * front car keeps the leading car's aerodynamic share. */
	for (i = src->n; i < n && src->n > 1; i += src->n)
		dst->aero_Ns2pm2[i] = src->aero_Ns2pm2[1];
	return 0;
}

int
consist_double(struct consist *dst, const struct consist *src)
{
	return consist_repeat(dst, src, 2 * src->n);
}
