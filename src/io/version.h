/*
 * version.h: the program version and git commit, passed in by the Makefile
 * (-DBAC_VERSION, -DBAC_GIT); these fallbacks serve other builds.
 */
#ifndef BAC_VERSION_H
#define BAC_VERSION_H

#ifndef BAC_VERSION
#define BAC_VERSION "unknown"
#endif
#ifndef BAC_GIT
#define BAC_GIT "unknown"
#endif

#endif
