/*
 * Runs the one-point mode analysis of thesis Table 6.7 (HORUS-2B, Mach 2.5,
 * 26.7 km, alpha 16.6 deg, gamma -8.4 deg, bank 55 deg) through the
 * stab-core C interface and prints eigenvalues and named modes.
 *
 * With a table file argument it also validates the table, evaluates it at
 * Mach 2, alpha 10 deg, beta 1 deg and analyses that point from the table.
 *
 * Output lines are "key value..." so that a test can parse them; numbers are
 * printed with 17 significant digits (round-trip exact for double).
 *
 * Build: see examples/c/Makefile and docs/c-interface.md.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "stab_core.h"

#define DEG (M_PI / 180.0)

static const StabVehicle HORUS_2B = {
    .mass = 26029.2, .ixx = 119180.0, .iyy = 769210.0, .izz = 805450.0,
    .s_ref = 110.0, .b_ref = 13.0, .c_ref = 23.0,
};

static void print_analysis(const char *prefix, const StabAnalysis *a) {
    for (int k = 0; k < STAB_STATE_COUNT; ++k) {
        printf("%s_eigenvalue %d %.17g %.17g\n", prefix, k, a->eigenvalue_re[k], a->eigenvalue_im[k]);
    }
    for (uint32_t k = 0; k < a->mode_count; ++k) {
        const StabMode *m = &a->modes[k];
        printf("%s_mode %s %.17g %.17g %s\n", prefix, stab_mode_label_abbreviation(m->label), m->re,
               m->im, stab_rating_name(m->rating));
    }
}

/* Thesis Table 6.7, derivatives per degree there, per radian here. */
static StabDerivatives table_6_7_derivatives(void) {
    StabDerivatives d = {0};
    d.drag = 0.1954;
    d.lift = 0.4014;
    d.drag_alpha = 0.019 / DEG;
    d.lift_alpha = 0.033 / DEG;
    d.side_beta = -0.017556 / DEG;
    d.pitch_alpha = 0.00072 / DEG;
    d.roll_beta = -0.0013594 / DEG;
    d.yaw_beta = -0.000484 / DEG;
    d.drag_mach = -0.04;
    d.lift_mach = -0.1;
    d.pitch_mach = 0.012;
    return d;
}

static StabCondition table_6_7_condition(void) {
    const double speed_of_sound = sqrt(1.4 * 287.05287 * 223.35);
    StabCondition c = {0};
    c.velocity = 2.5 * speed_of_sound;
    c.altitude = 26700.0;
    c.density = 0.0301677;
    c.speed_of_sound = speed_of_sound;
    c.flight_path_angle = -8.4 * DEG;
    c.alpha = 16.6 * DEG;
    c.beta = 0.0;
    c.bank_angle = 55.0 * DEG;
    c.flight_path_rate_kind = STAB_FLIGHT_PATH_RATE_EQUILIBRIUM;
    return c;
}

static int analyse_table(const char *path) {
    FILE *file = fopen(path, "rb");
    if (!file) {
        printf("table_status cannot_open\n");
        return 1;
    }
    fseek(file, 0, SEEK_END);
    long size = ftell(file);
    fseek(file, 0, SEEK_SET);
    uint8_t *bytes = malloc(size > 0 ? (size_t)size : 1);
    size_t got = bytes ? fread(bytes, 1, (size_t)size, file) : 0;
    fclose(file);
    if (!bytes || got != (size_t)size) {
        printf("table_status cannot_read\n");
        free(bytes);
        return 1;
    }
    StabTable table;
    int32_t status = stab_table_validate(bytes, got, &table);
    printf("table_status %s\n", stab_status_name(status));
    if (status != STAB_OK) {
        free(bytes);
        return 1;
    }
    StabQuery query = {0};
    query.mach = 2.0;
    query.alpha = 10.0 * DEG;
    query.beta = 1.0 * DEG;
    query.policy = STAB_DOMAIN_ERROR;
    query.transfer_moments = 0;
    StabEvaluation evaluation;
    status = stab_table_evaluate(&table, &query, &evaluation);
    printf("evaluate_status %s %s\n", stab_status_name(status), evaluation.detail);
    const StabCoefficients *v = &evaluation.value;
    printf("coefficients %.17g %.17g %.17g %.17g %.17g %.17g\n", v->drag, v->lift, v->side, v->roll,
           v->pitch, v->yaw);
    printf("cl_alpha %.17g\n", evaluation.derivatives.lift_alpha);

    StabCondition condition = table_6_7_condition();
    condition.velocity = 2.0 * condition.speed_of_sound;
    condition.alpha = query.alpha;
    condition.bank_angle = 30.0 * DEG;
    StabAnalysis analysis;
    status = stab_analyse_table_point(&HORUS_2B, &condition, &table, &query, &analysis);
    printf("table_analysis_status %s\n", stab_status_name(status));
    if (status == STAB_OK) {
        print_analysis("table", &analysis);
    }
    /* Outside the table with the error policy: a typed failure, not a crash. */
    query.mach = 9.0;
    status = stab_table_evaluate(&table, &query, &evaluation);
    printf("out_of_domain_status %s %s\n", stab_status_name(status), evaluation.detail);
    free(bytes);
    return 0;
}

int main(int argc, char **argv) {
    const StabDerivatives derivatives = table_6_7_derivatives();
    const StabCondition condition = table_6_7_condition();
    StabAnalysis analysis;
    int32_t status = stab_analyse_point(&HORUS_2B, &condition, &derivatives, &analysis);
    printf("status %s\n", stab_status_name(status));
    if (status != STAB_OK) {
        printf("detail %s\n", analysis.detail);
        return 1;
    }
    print_analysis("thesis", &analysis);

    /* Error handling: a non-positive mass names the field; NULL is reported. */
    StabVehicle broken = HORUS_2B;
    broken.mass = -1.0;
    status = stab_analyse_point(&broken, &condition, &derivatives, &analysis);
    printf("bad_mass_status %s %s\n", stab_status_name(status), analysis.detail);
    status = stab_analyse_point(NULL, &condition, &derivatives, &analysis);
    printf("null_status %s\n", stab_status_name(status));

    if (argc > 1) {
        return analyse_table(argv[1]);
    }
    return 0;
}
