#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <valvefsi/mesh_motion/boundary_distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace valvefsi
{
  template <int dim>
  double
  point_segment_distance(const dealii::Point<dim> &p,
                         const dealii::Point<dim> &a,
                         const dealii::Point<dim> &b)
  {
    const dealii::Tensor<1, dim> ab = b - a;
    const double                 l2 = ab.norm_square();
    double                       s  = 0;
    if (l2 > 0)
      s = std::clamp(((p - a) * ab) / l2, 0.0, 1.0);
    return (p - (a + s * ab)).norm();
  }



  double
  point_triangle_distance(const dealii::Point<3> &p,
                          const dealii::Point<3> &a,
                          const dealii::Point<3> &b,
                          const dealii::Point<3> &c)
  {
    // Inside the prism over the triangle: the distance to its plane;
    // otherwise the nearest of the three edges.
    const dealii::Tensor<1, 3> ab = b - a, ac = c - a, ap = p - a;
    const dealii::Tensor<1, 3> n  = dealii::cross_product_3d(ab, ac);
    const double               n2 = n.norm_square();
    if (n2 > 0)
      {
        const double d  = (ap * n) / n2;
        const auto   q  = p - d * n; // projection onto the plane
        const auto   u  = dealii::cross_product_3d(b - q, c - q) * n;
        const auto   v  = dealii::cross_product_3d(c - q, a - q) * n;
        const auto   w  = dealii::cross_product_3d(a - q, b - q) * n;
        const bool   in = (u >= 0 && v >= 0 && w >= 0);
        if (in)
          return std::abs(d) * std::sqrt(n2);
      }
    return std::min({point_segment_distance<3>(p, a, b),
                     point_segment_distance<3>(p, b, c),
                     point_segment_distance<3>(p, c, a)});
  }



  template <int dim>
  void
  BoundaryDistance<dim>::add_face(
    const std::vector<dealii::Point<dim>> &vertices)
  {
    if constexpr (dim == 2)
      {
        Assert(vertices.size() == 2, dealii::ExcInternalError());
        simplices.push_back({{vertices[0], vertices[1]}});
        size_min = std::min(size_min, vertices[0].distance(vertices[1]));
      }
    else if constexpr (dim == 3)
      {
        Assert(vertices.size() == 4, dealii::ExcInternalError());
        // deal.II's quadrilateral: vertices 0, 1, 3, 2 around the face
        simplices.push_back({{vertices[0], vertices[1], vertices[3]}});
        simplices.push_back({{vertices[0], vertices[3], vertices[2]}});
        const double area =
          0.5 * (dealii::cross_product_3d(vertices[1] - vertices[0],
                                          vertices[3] - vertices[0])
                   .norm() +
                 dealii::cross_product_3d(vertices[3] - vertices[0],
                                          vertices[2] - vertices[0])
                   .norm());
        size_min = std::min(size_min, std::sqrt(area));
      }
    ++face_count;
  }



  template <int dim>
  void
  BoundaryDistance<dim>::gather(MPI_Comm comm)
  {
    // (flattened to doubles for the exchange)
    std::vector<double> flat;
    flat.reserve(simplices.size() * dim * dim);
    for (const auto &s : simplices)
      for (const auto &p : s)
        for (unsigned int d = 0; d < dim; ++d)
          flat.push_back(p[d]);
    const auto all = dealii::Utilities::MPI::all_gather(comm, flat);
    simplices.clear();
    for (const auto &part : all)
      for (std::size_t i = 0; i + dim * dim <= part.size(); i += dim * dim)
        {
          Simplex s;
          for (unsigned int v = 0; v < dim; ++v)
            for (unsigned int d = 0; d < dim; ++d)
              s[v][d] = part[i + v * dim + d];
          simplices.push_back(s);
        }
    face_count = dealii::Utilities::MPI::sum(face_count, comm);
    size_min   = dealii::Utilities::MPI::min(size_min, comm);
  }



  template <int dim>
  double
  BoundaryDistance<dim>::distance(const dealii::Point<dim> &p) const
  {
    double d = std::numeric_limits<double>::max();
    for (const auto &s : simplices)
      {
        if constexpr (dim == 2)
          d = std::min(d, point_segment_distance<2>(p, s[0], s[1]));
        else if constexpr (dim == 3)
          d = std::min(d, point_triangle_distance(p, s[0], s[1], s[2]));
      }
    return d;
  }



  template <int dim>
  std::size_t
  BoundaryDistance<dim>::n_faces() const
  {
    return face_count;
  }



  template <int dim>
  double
  BoundaryDistance<dim>::min_face_size() const
  {
    return face_count > 0 ? size_min : 0.0;
  }



  template double
  point_segment_distance<2>(const dealii::Point<2> &,
                            const dealii::Point<2> &,
                            const dealii::Point<2> &);
  template double
  point_segment_distance<3>(const dealii::Point<3> &,
                            const dealii::Point<3> &,
                            const dealii::Point<3> &);
  template class BoundaryDistance<2>;
  template class BoundaryDistance<3>;
} // namespace valvefsi
