/*
 * png.c: PNG writing (in memory, then atomically to disk) and reading with
 * libpng; see png.h. libpng reports errors by longjmp: the error handler
 * keeps libpng's message so the bac_err can quote it.
 */
#include "io/png.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/output.h"

typedef struct {
    unsigned char *data;
    size_t len, cap;
    int nomem;
    char msg[200]; /* libpng's error message, if any */
} png_mem;

static void on_error(png_structp png, png_const_charp msg)
{
    png_mem *m = png_get_error_ptr(png);
    if (m)
        snprintf(m->msg, sizeof m->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* warnings are not errors; nothing here prints */
}

static void mem_write(png_structp png, png_bytep buf, size_t n)
{
    png_mem *m = png_get_io_ptr(png);
    if (m->len + n > m->cap) {
        size_t cap = m->cap ? m->cap : 65536;
        while (cap < m->len + n)
            cap *= 2;
        unsigned char *d = realloc(m->data, cap);
        if (!d) {
            m->nomem = 1;
            png_error(png, "out of memory");
        }
        m->data = d;
        m->cap = cap;
    }
    memcpy(m->data + m->len, buf, n);
    m->len += n;
}

static void mem_flush(png_structp png) { (void)png; }

/* Encode into m; 0 on success. Separate function so that no local of the
 * caller is live across the longjmp. */
static int encode(png_mem *m, int width, int height, const unsigned char *rgba)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, m, on_error, on_warning);
    if (!png)
        return -1;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_set_write_fn(png, m, mem_write, mem_flush);
    /* Level 6 is libpng's default; rendered frames with smooth fields
     * compress well with the adaptive filters. */
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height; y++)
        png_write_row(png, rgba + (size_t)y * (size_t)width * 4);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
}

static bac_status write_png(const char *path, int width, int height, const unsigned char *rgba,
                            int in_place, bac_err *err)
{
    if (!path || !*path)
        return bac_fail(err, BAC_EINPUT, "png: empty file name");
    if (width < 1 || height < 1 || width > 1000000 || height > 1000000)
        return bac_fail(err, BAC_EINPUT, "png: '%s': size must be >= 1 x 1, got %d x %d",
                        path, width, height);
    if (!rgba)
        return bac_fail(err, BAC_EINPUT, "png: '%s': no pixels", path);
    /* Split path into folder and name for bac_out_write_atomic. */
    char dir[4096];
    const char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
    if (!*name)
        return bac_fail(err, BAC_EINPUT, "png: '%s' names a folder, not a file", path);
    if (!slash) {
        strcpy(dir, ".");
    } else {
        size_t n = (size_t)(slash - path);
        if (n >= sizeof dir)
            return bac_fail(err, BAC_EINPUT, "png: path too long: '%.40s...'", path);
        memcpy(dir, path, n);
        dir[n] = '\0';
        if (n == 0)
            strcpy(dir, "/");
    }
    png_mem m = {0};
    if (encode(&m, width, height, rgba) != 0) {
        free(m.data);
        if (m.nomem || !m.msg[0])
            return bac_fail(err, BAC_ENOMEM, "png: out of memory encoding '%s'", path);
        return bac_fail(err, BAC_EIO, "png: cannot encode '%s': %s", path, m.msg);
    }
    bac_status st = in_place ? bac_out_write_plain(path, (const char *)m.data, m.len, err)
                             : bac_out_write_atomic(dir, name, (const char *)m.data, m.len, err);
    free(m.data);
    return st;
}

bac_status bac_png_write_rgba(const char *path, int width, int height,
                              const unsigned char *rgba, bac_err *err)
{
    return write_png(path, width, height, rgba, 0, err);
}

bac_status bac_png_write_rgba_in_place(const char *path, int width, int height,
                                       const unsigned char *rgba, bac_err *err)
{
    return write_png(path, width, height, rgba, 1, err);
}

/* Decode f into *out; 0 on success (see encode for why a function). */
static int decode(png_mem *m, FILE *f, int *width, int *height, unsigned char **out)
{
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, m, on_error, on_warning);
    if (!png)
        return -1;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        return -1;
    }
    unsigned char *volatile data = NULL;
    png_bytep *volatile rows = NULL;
    if (setjmp(png_jmpbuf(png))) {
        free(data);
        free(rows);
        png_destroy_read_struct(&png, &info, NULL);
        return -1;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
    int ct = png_get_color_type(png, info), bd = png_get_bit_depth(png, info);
    if (bd == 16)
        png_set_strip_16(png);
    if (ct == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if ((ct == PNG_COLOR_TYPE_GRAY || ct == PNG_COLOR_TYPE_GRAY_ALPHA) && bd < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    if (ct == PNG_COLOR_TYPE_GRAY || ct == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (!(ct & PNG_COLOR_MASK_ALPHA))
        png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    if (w < 1 || h < 1 || w > 1000000 || h > 1000000 ||
        png_get_rowbytes(png, info) != (size_t)w * 4)
        png_error(png, "unsupported image layout");
    data = malloc((size_t)w * h * 4);
    rows = malloc(h * sizeof *rows);
    if (!data || !rows) {
        m->nomem = 1;
        png_error(png, "out of memory");
    }
    for (png_uint_32 y = 0; y < h; y++)
        rows[y] = data + (size_t)y * w * 4;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    free(rows);
    *width = (int)w;
    *height = (int)h;
    *out = data;
    return 0;
}

bac_status bac_png_read_rgba(const char *path, int *width, int *height,
                             unsigned char **rgba, bac_err *err)
{
    *rgba = NULL;
    *width = *height = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return bac_fail(err, BAC_EIO, "png: cannot open '%s': %s", path, strerror(errno));
    unsigned char sig[8];
    if (fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
        fclose(f);
        return bac_fail(err, BAC_EIO, "png: '%s' is not a PNG file", path);
    }
    rewind(f);
    png_mem m = {0};
    int rc = decode(&m, f, width, height, rgba);
    fclose(f);
    if (rc != 0) {
        if (m.nomem)
            return bac_fail(err, BAC_ENOMEM, "png: out of memory reading '%s'", path);
        return bac_fail(err, BAC_EIO, "png: cannot read '%s': %s", path,
                        m.msg[0] ? m.msg : "libpng failed");
    }
    return BAC_OK;
}
