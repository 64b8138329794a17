/*
 * vtk.h: the flow, the rods, the blobs and the streamlines of an instant as
 * VTK XML files that ParaView (and VisIt, and any VTK reader) opens, and a
 * ParaView collection (.pvd) indexing a numbered series of them.
 *
 * What: each function builds one whole file as text in memory (malloc'd,
 * *text NUL-terminated, *len its size without the NUL; the caller frees
 * it). The caller writes the files of one step with bac_out_stage and
 * bac_out_commit (src/io/output.h), so a step's files appear together or
 * not at all. What not: nothing here opens a file, prints or chooses names;
 * no binary or compressed encoding, no 3D field.
 *
 * Encoding: ASCII XML (format="ascii"), one tuple a line, readable and
 * checked by any XML parser (tests/test_vtk.c reads them back with expat).
 * Numbers: double data with %.17g, float data (the flow grid's velocity and
 * speed, stored as float in bac_field) with %.9g: both round-trip exactly.
 * Integers (connectivity, offsets, indices) as Int64 (VTK's id type).
 *
 * Non-finite values are refused, not written: BAC_ENUM naming the array
 * and the index. VTK 9.1's ASCII reader takes "nan" (checked with Debian's
 * python3-vtk9), but older ones parse with C++ istream >>, which stops at
 * "nan" or "inf": the array then reads short and ParaView refuses the file
 * ("data array too short"); writing 0 instead would draw a still fluid
 * where the computation failed. A non-finite flow means an upstream solve
 * went wrong (the solver refuses non-finite results with BAC_ENUM too),
 * and the error says where.
 *
 * Units (docs/model.md section 1, those of bac_instant): lengths L_c, velocities
 * L_c/T, blob forces mu L_c^2/T (bac_instant.lambda: the force each blob
 * exerts on the fluid), time T. Nothing is converted: a bac_field computed
 * in other units is written in those.
 *
 * The files:
 *
 *  field (.vts, VTKFile type="StructuredGrid"): the node grid of a bac_field
 *    in the plane y (normally 0, the mid-plane), WholeExtent and Extent
 *    "0 nx-1 0 0 0 nz-1": nx x 1 x nz points, x fastest then z, so point
 *    j * nx + i is node (i, j) as in bac_field. Points Float64 (x0 + i dx,
 *    y, z0 + j dz). PointData (Vectors="velocity" Scalars="speed"):
 *      velocity  Float32, 3 components (ux, 0, uz), L_c/T
 *      speed     Float32, 1 component sqrt(ux^2 + uz^2), L_c/T
 *    ParaView: colour by speed; Glyph (arrows) or Stream Tracer on velocity.
 *
 *  rods (.vtp, VTKFile type="PolyData"): each rod n a line cell from
 *    centre - (L/2) axis to centre + (L/2) axis in the plane y = 0 (the
 *    tips, caps included: L = rod_length tip to tip), points 2n and 2n+1.
 *    Points Float64 (L_c); Lines: connectivity 0 1 2 3 ..., offsets
 *    2 4 6 ...; CellData (Scalars="rod"):
 *      rod     Int64, the rod's index 0..nrods-1 (the colony's order)
 *      radius  Float64, the rod's radius (L_c)
 *    FieldData TimeValue (Float64, 1 tuple): the instant's time t (T).
 *    ParaView: Tube filter with Radius the radius value draws the cells.
 *
 *  blobs (.vtp, PolyData): each blob a point and a vertex cell (Verts:
 *    connectivity 0 1 2 ..., offsets 1 2 3 ...), Points Float64 the blob
 *    centres (L_c, lab frame, 3D: a blob may sit off the mid-plane);
 *    PointData (Vectors="force"):
 *      force   Float64, 3 components: lambda, the force the blob exerts on
 *              the fluid, mu L_c^2/T
 *    FieldData TimeValue (t, T) and blob_radius (Float64, 1 tuple, L_c).
 *    ParaView: Glyph, sphere, scale factor 2 * blob_radius; or arrows on
 *    force. (A separate file rather than vertices in the rods file, so that
 *    every point and cell array means the same thing on every entry.)
 *
 *  lines (.vtp, PolyData): each streamline a polyline cell of its points at
 *    (x, y, z), in the direction of the flow (a closed line repeats its
 *    first point at the end); Points Float64 (L_c); Lines: connectivity
 *    0 .. total-1, offsets the running point count; CellData:
 *      line    Int64, the line's index in bac_streamlines
 *    No lines (a still fluid) is a valid empty file (0 points, 0 cells).
 *
 *  points (.vtp, PolyData; evolve's bodies and tracers): each point a
 *    vertex cell (Verts as for the blobs), Points Float64 (L_c, lab
 *    frame); PointData (Scalars the id array):
 *      <id_name>  Int64, the point's number: ids[k] (a blob's body, from
 *                 1), or k + 1 (a tracer's, from 1, the file's order)
 *      <vec_name> Float64, 3 components (a blob's force on the fluid,
 *                 mu L_c^2/T), only when vec is given
 *    FieldData TimeValue (t, T) and, radius > 0, blob_radius (L_c).
 *    No points is a valid empty file.
 *
 *  collection (.pvd, VTKFile type="Collection"): one
 *    <DataSet timestep="t" group="" part="p" file="name"/> per time step and
 *    file. Time steps are written in the order given; files of one step
 *    with different parts are shown together (as blocks of one multiblock
 *    data set), the same part across steps is one series in time. File
 *    names are written as given (UTF-8, XML-escaped), and ParaView reads
 *    them relative to the .pvd's folder: give names, not paths.
 *    ParaView: File > Open the .pvd, Apply, then play the time steps
 *    (VCR controls); the Time column is timestep, in T.
 *
 * Errors: BAC_EINPUT for misuse (NULL, a bad size, a file name that is not
 * UTF-8 or holds a control character), BAC_ENUM for a non-finite value,
 * BAC_ENOMEM; the message starts "vtk:". On failure *text is NULL and *len
 * 0. Nothing prints.
 */
#ifndef BAC_VTK_H
#define BAC_VTK_H

#include <stddef.h>

#include "core/bac_err.h"
#include "flow/flow.h"
#include "period/instant.h"
#include "flow/streamlines.h"

/* The grid of f (nx, nz >= 2, its arrays set) in the plane y as a .vts. */
bac_status bac_vtk_field_text(const bac_field *f, double y, char **text, size_t *len,
                              bac_err *err);

/* The rods of in (nrods >= 1, rod_length and rod_radius > 0) as a .vtp. */
bac_status bac_vtk_rods_text(const bac_instant *in, char **text, size_t *len, bac_err *err);

/* The blobs of in (nblobs >= 1) with their forces lambda as a .vtp. */
bac_status bac_vtk_blobs_text(const bac_instant *in, char **text, size_t *len, bac_err *err);

/* The lines of sl (count >= 0, each n >= 1 points) in the plane y as a .vtp. */
bac_status bac_vtk_lines_text(const bac_streamlines *sl, double y, char **text, size_t *len,
                              bac_err *err);

/* Points and what each carries (the points layout above). */
typedef struct {
    size_t n;
    const double *xyz;   /* 3 n, L_c */
    const char *id_name; /* "body", "tracer" */
    const long *ids;     /* n, or NULL: 1 .. n */
    const char *vec_name;
    const double *vec;   /* 3 n, or NULL: none */
    double t;            /* T */
    double radius;       /* L_c; <= 0: not written */
} bac_vtk_points;

bac_status bac_vtk_points_text(const bac_vtk_points *pt, char **text, size_t *len, bac_err *err);

/* A collection of n >= 0 time steps of nparts >= 1 files each: step k at
 * times[k] (finite) with files[k * nparts + p] as part p; a NULL name is a
 * part missing at that step (left out). */
bac_status bac_vtk_pvd_text(int n, const double *times, const char *const *files, int nparts,
                            char **text, size_t *len, bac_err *err);

#endif
