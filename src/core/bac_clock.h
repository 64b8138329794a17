/*
 * bac_clock.h: the one wall clock of bacillaria, for the timings every
 * layer reports (period wall time, optimiser levels, sweep rate, frame
 * stages, the explorer's pacing). Monotonic, so a clock change never makes
 * a time negative. Nothing prints.
 */
#ifndef BAC_CLOCK_H
#define BAC_CLOCK_H

/* Seconds on CLOCK_MONOTONIC (an arbitrary origin: use differences). */
double bac_clock_seconds(void);

#endif
