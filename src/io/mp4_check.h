/*
 * mp4_check.h: is a file that an external tool (ffmpeg) wrote a whole MP4?
 * What `bacillaria movie` asks before it puts a movie in place of an older
 * one: ffmpeg can exit 0 after a late write error (a full disk while it
 * writes the index) and leave a broken file.
 *
 * The check is structural, on the ISO base media file format's top-level
 * boxes (ISO/IEC 14496-12): each box is a 32-bit big-endian size and a
 * four-character type (size 1: a 64-bit size follows; size 0: to the end of
 * the file); the boxes must tile the file exactly, the first be `ftyp`, and
 * a `moov` (the index) and a non-empty `mdat` (the frames) be there. A
 * truncated file, a file of another kind and an empty one fail it. Written
 * by hand because it is 60 lines and needs no library; ffprobe (when on
 * PATH) then counts the frames (cmd_render.c).
 *
 * Nothing prints; msg gets one line naming what is wrong.
 */
#ifndef BAC_MP4_CHECK_H
#define BAC_MP4_CHECK_H

#include <stddef.h>

/* 1 if path is a whole MP4 as above, else 0 with the reason in msg. */
int bac_mp4_whole(const char *path, char *msg, size_t cap);

#endif
