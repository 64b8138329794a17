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
 * Nothing here prints. No memory is handed to the caller but the data.
 *
 * The data's L are converted with the scene's aspect (L in L_r) and
 * checked against it, so once the scene is final (flags after the file,
 * a second file) bac_scene_file_sliding_final reads them again if its
 * aspect is not the one they were read with: the numbers are then the same
 * in every order of flags and files.
 */
#ifndef BAC_SCENE_FILE_H
#define BAC_SCENE_FILE_H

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

#endif
