/*
 * scene_file.h: read a bacillaria scene from an INI file.
 *
 * Format: one [scene] section whose keys are the long flag names of the
 * parameter table in src/model/scene.h, '_' accepted for '-':
 *
 *     # a colony of 16 rods
 *     [scene]
 *     nrods = 16
 *     aspect = 8.7          ; inline comments start with ';' or '#'
 *     blobs-per-rod = auto
 *
 * Whole-line comments start with '#' or ';'. Values are applied in file
 * order onto the scene passed in, so its values (defaults, or earlier CLI
 * flags) persist for keys the file does not mention; a key given twice takes
 * the last value. A key outside [scene], an unknown section (even empty), an
 * unknown key, a bad value, a malformed line, text after a section header
 * on its line, or a line longer than 198 characters is an error
 * (BAC_EINPUT) naming file and line (lines end at LF, CR LF, or in a file
 * without LF at CR):
 *     "scene.ini:3: unknown key 'nrod'"
 *     "scene.ini:4: nrods must be >= 2, got 1"
 * Only the first error (in line order) is reported. On any error *scene is
 * left untouched. Cross-parameter checks (bac_scene_layout) are the
 * caller's: a file may leave the layout to later flags.
 *
 * An optional [sliding] section names sliding data (src/io/sliding_file.h)
 * for the sliding law "table":
 *
 *     [sliding]
 *     file = stroke.csv     ; relative to the scene file's folder
 *     period = 20           ; t in seconds over this period (default: in T)
 *     units = L_r           ; or h
 *
 * The data are read once the whole file is in (for its nrods and aspect),
 * the scene then owns them (bac_scene_take_sliding, src/model/scene.h:
 * the data it had are released; the scene passed in must own its data)
 * and its law is "table"; a bad key or a bad data file is an error as
 * above. Whoever holds the scene clears it (bac_scene_clear).
 *
 * bac_scene_read_file reads regular files only (a folder or a FIFO, which
 * would wait for a writer, is BAC_EINPUT) of at most 1 MiB without NUL.
 *
 * Nothing here prints. No memory is handed to the caller but the data
 * (and the bodies' array below).
 *
 * The data's L are converted with the scene's aspect (L in L_r) and
 * checked against it, so once the scene is final (flags after the file,
 * a second file) bac_scene_file_sliding_final reads them again if its
 * aspect is not the one they were read with: the numbers are then the same
 * in every order of flags and files.
 *
 * Several bodies (bac_scene_read_bodies_*, for `bacillaria evolve`): each
 * [body] section is one body, in file order, at most max of them:
 *
 *     [scene]               ; what the bodies share
 *     nrods = 6
 *     quality = preview
 *     [body]
 *     centre = 0.8, 0, 0    ; its centre of mass at t = 0, L_c
 *     [body]
 *     centre = -0.8, 0, 0
 *     orientation = 0,0,0,1 ; body frame -> lab, w,x,y,z (default 1,0,0,0)
 *     phase = 0.5           ; its sliding's time at t = 0, T (default 0)
 *     nrods = 8             ; any [scene] key: this body's own
 *     [sliding]             ; after a [body]: that body's own data
 *     file = stroke.csv
 *
 * The rule: every body starts from the scene as the file's [scene]
 * sections leave it (applied onto the scene passed in, as without bodies:
 * its earlier flags persist), then takes its own keys; so [scene] gives
 * the defaults the bodies share, and a [scene] after a [body] is an error
 * (its values would apply to some bodies only). A body's keys are the
 * [scene] keys (the same rows, values and messages) and centre = x,y,z,
 * orientation = w,x,y,z (four numbers not all 0, stored as given: the run
 * normalises it, as --orientation's) and phase = S (in [-1e6, 1e6]); the
 * messages name file and line:
 *     "pair.ini:9: centre must be 3 numbers x,y,z, got '1,2'"
 *     "pair.ini:12: more than 64 bodies (at most 64)"
 * A [sliding] above the first [body] is every body's: its data are read
 * for each body's own scene (its nrods and aspect) as for the scene's; a
 * [sliding] after a [body] is that body's own, read for it alone (errors
 * in either then name the body: "pair.ini: the [body] at line 5: ..."),
 * and the body's law is "table". A file without [body] gives no bodies
 * and reads as bac_scene_read_string does. bac_scene_read_string and
 * bac_scene_read_file refuse a [body] (one scene; only evolve reads
 * bodies) at its line: "pair.ini:6: a [body] section: a scene of several
 * bodies is read by bacillaria evolve only (...)".
 *
 * Each body's scene owns one reference to its sliding data (scene.h's
 * rule: bac_scene_copy, or the data read for it): bac_scene_bodies_clear
 * clears every body's scene and frees the array. On any error the scene
 * is untouched and no bodies are given (n 0). A body's cross-parameter
 * checks (bac_scene_layout) and kind defaults are the caller's, as the
 * scene's are.
 */
#ifndef BAC_SCENE_FILE_H
#define BAC_SCENE_FILE_H

#include <stddef.h>

#include "core/bac_err.h"
#include "model/scene.h"

/* Parse text (NUL-terminated, the whole file) as a scene file; filename is
 * used in messages only ("<string>" if NULL). */
bac_status bac_scene_read_string(const char *text, const char *filename,
                                 bac_scene *scene, bac_err *err);

/* Read the file at path (at most 1 MiB, no NUL bytes) and parse it as
 * above. An unreadable file is BAC_EIO: "scene: cannot read 'path': ...". */
bac_status bac_scene_read_file(const char *path, bac_scene *scene,
                               bac_err *err);

/* The scene's sliding data read again for its final aspect (a no-op if
 * they were read with it, or are not a file's: from.path ""), the new data
 * replacing the old in the scene (released). */
bac_status bac_scene_file_sliding_final(bac_scene *scene, bac_err *err);

/* The most bodies a file may ask for, whatever max is given. */
#define BAC_SCENE_BODIES_LIMIT 9999

typedef struct {
    bac_scene scene;       /* its own: owns a reference to its sliding data */
    double centre[3];      /* at t = 0, L_c (default 0,0,0) */
    double orientation[4]; /* body frame -> lab at t = 0, as given (default 1,0,0,0) */
    double phase;          /* the sliding's time at t = 0, T (default 0) */
    int line;              /* the line of its [body] header */
} bac_scene_body;

typedef struct {
    size_t n;              /* 0: the file has no [body] */
    bac_scene_body *body;  /* n, malloc'd */
} bac_scene_bodies;

/* As bac_scene_read_string / bac_scene_read_file, and the file's [body]
 * sections (at most max, 1 .. BAC_SCENE_BODIES_LIMIT) into *bodies, which
 * the caller clears with bac_scene_bodies_clear. */
bac_status bac_scene_read_bodies_string(const char *text, const char *filename, size_t max,
                                        bac_scene *scene, bac_scene_bodies *bodies,
                                        bac_err *err);
bac_status bac_scene_read_bodies_file(const char *path, size_t max, bac_scene *scene,
                                      bac_scene_bodies *bodies, bac_err *err);
void bac_scene_bodies_clear(bac_scene_bodies *b); /* zeroed after */

/* n numbers (3 or 4) separated by commas into out, what naming them in
 * messages ("centre must be 3 numbers x,y,z, got '1,2'"); an orientation,
 * 4 of them not all 0 ("orientation: the quaternion '0,0,0,0' has length
 * 0"). evolve's --centre and --orientation read with these too. */
bac_status bac_scene_parse_numbers(const char *s, int n, const char *what, double *out,
                                   bac_err *err);
bac_status bac_scene_parse_orientation(const char *s, const char *what, double q[4],
                                       bac_err *err);

#endif
