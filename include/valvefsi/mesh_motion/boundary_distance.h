#ifndef valvefsi_mesh_motion_boundary_distance_h
#define valvefsi_mesh_motion_boundary_distance_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>

#include <array>
#include <limits>
#include <vector>

namespace valvefsi
{
  /**
   * Distance from a point to a set of boundary faces, for the
   * distance-based stiffening of the mesh motion. A face is taken with
   * straight sides through its vertices: a segment in 2D, two triangles per
   * quadrilateral in 3D (curved faces are replaced by their chords). Each
   * rank adds the faces of its own cells, gather() collects them on every
   * rank; distance() is then a brute-force minimum over all faces (the
   * distances are computed once, at setup).
   */
  template <int dim>
  class BoundaryDistance
  {
  public:
    /// A face by its vertices in deal.II's order (2 in 2D, 4 in 3D).
    void
    add_face(const std::vector<dealii::Point<dim>> &vertices);

    /// Collect the faces of all ranks on every rank (collective).
    void
    gather(MPI_Comm comm);

    /// The distance from @p p to the nearest face.
    double
    distance(const dealii::Point<dim> &p) const;

    /// Number of faces (after gather(): over all ranks).
    std::size_t
    n_faces() const;

    /// Smallest face size (length in 2D, square root of the area in 3D).
    double
    min_face_size() const;

  private:
    /// segments in 2D, triangles in 3D
    using Simplex = std::array<dealii::Point<dim>, dim>;
    std::vector<Simplex> simplices;
    std::size_t          face_count = 0;
    double               size_min   = std::numeric_limits<double>::max();
  };

  /// Distance from @p p to the segment [a, b].
  template <int dim>
  double
  point_segment_distance(const dealii::Point<dim> &p,
                         const dealii::Point<dim> &a,
                         const dealii::Point<dim> &b);

  /// Distance from @p p to the triangle (a, b, c) in 3D.
  double
  point_triangle_distance(const dealii::Point<3> &p,
                          const dealii::Point<3> &a,
                          const dealii::Point<3> &b,
                          const dealii::Point<3> &c);
} // namespace valvefsi

#endif
