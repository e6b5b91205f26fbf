#ifndef valvefsi_shell_patch_io_h
#define valvefsi_shell_patch_io_h

#include <valvefsi/shell/nurbs_patch.h>

#include <ostream>
#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * Reading and writing NURBS patches.
     *
     * The ValveFSI patch format (documented in doc/shell.md; '#' starts a
     * comment, one or more patches per file):
     *   patch <name>
     *   degrees <p> <q>
     *   knots_u <t_0> ... <t_{n_u+p}>
     *   knots_v <s_0> ... <s_{n_v+q}>
     *   control_points <n_u> <n_v>
     *   <x> <y> <z> <w>          (n_u n_v rows, u fastest)
     *   end
     *
     * tIGAr's legacy multipatch control-mesh files (smesh.<i>.txt, one patch
     * each): line 1 the space dimension (3), line 2 the degrees, line 3 the
     * numbers of control points, then one line per knot vector, then the
     * rows "x y z w" (u fastest; coordinates not multiplied by w).
     *
     * Errors throw std::invalid_argument naming the file and line.
     */
    std::vector<NurbsPatch>
    read_patch_file(const std::string &filename);

    NurbsPatch
    read_smesh_file(const std::string &filename);

    void
    write_patches(std::ostream &out, const std::vector<NurbsPatch> &patches);
  } // namespace shell
} // namespace valvefsi

#endif
