/* Hex topology in VTK / Exodus node order: the one table used by host code, the reference
 * backend and the OpenCL kernels.
 *
 *        7-------6        corners 0-3: bottom face (z = 0), counter-clockwise seen from +z
 *       /|      /|        corners 4-7: top face, corner i+4 above corner i
 *      4-------5 |
 *      | 3-----|-2
 *      |/      |/
 *      0-------1
 */
#ifndef HEXSMOOTH_HEX_TOPOLOGY_H
#define HEXSMOOTH_HEX_TOPOLOGY_H

#include "hs_portable.h"

#define HS_HEX_CORNERS 8
#define HS_HEX_EDGES 12
#define HS_HEX_FACES 6

/* The three edge neighbours of each corner, ordered (E_i, E_j, E_k) so that the determinant of the
 * edge vectors is positive for a right-handed (valid) hex: the ordered edges of paper Fig. 1. */
HS_CONSTANT int hs_hex_corner_edges[HS_HEX_CORNERS][3] = {
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

HS_CONSTANT int hs_hex_edges[HS_HEX_EDGES][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                                 {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

/* Faces with outward normals by the right-hand rule. */
HS_CONSTANT int hs_hex_faces[HS_HEX_FACES][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                                 {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

#endif
