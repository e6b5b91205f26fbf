#include <deal.II/lac/vector.h>

#include <valvefsi/wall/solid_cell_assembler.h>

namespace valvefsi
{
  using dealii::SymmetricTensor;
  using dealii::Tensor;

  template <int dim>
  SolidCellAssembler<dim>::SolidCellAssembler(
    const SolidMaterial<dim>    &material,
    const double                 density,
    const double                 damping,
    const dealii::Function<dim> *body_force)
    : material(material)
    , density(density)
    , damping(damping)
    , body_force(body_force)
  {}



  template <int dim>
  void
  SolidCellAssembler<dim>::add_cell(const dealii::FEValues<dim> &fv,
                                    const CellFields            &fields,
                                    const Factors               &factors,
                                    const unsigned int           n_c,
                                    const bool                   with_matrix,
                                    std::vector<double>         &R,
                                    std::vector<double>         &K) const
  {
    Assert(fields.displacement != nullptr, dealii::ExcInternalError());
    const unsigned int                   n_s = fv.dofs_per_cell;
    const unsigned int                   n_q = fv.n_quadrature_points;
    const auto                          &Dc  = *fields.displacement;
    std::vector<Tensor<1, dim>>          dN(n_s);
    std::vector<double>                  N(n_s);
    std::vector<SymmetricTensor<2, dim>> B(dim * n_s), CB(dim * n_s);
    dealii::Vector<double>               f_values(dim);
    const double mass_factor = density * (factors.ca + damping * factors.cv);

    for (unsigned int q = 0; q < n_q; ++q)
      {
        const double JxW = fv.JxW(q);
        for (unsigned int a = 0; a < n_s; ++a)
          {
            N[a]  = fv.shape_value(a, q);
            dN[a] = fv.shape_grad(a, q);
          }
        Tensor<2, dim> F;
        Tensor<1, dim> v, acc, f;
        for (unsigned int i = 0; i < dim; ++i)
          F[i][i] = 1;
        for (unsigned int a = 0; a < n_s; ++a)
          for (unsigned int i = 0; i < dim; ++i)
            {
              for (unsigned int k = 0; k < dim; ++k)
                F[i][k] += Dc[a][i] * dN[a][k];
              if (fields.velocity != nullptr)
                v[i] += (*fields.velocity)[a][i] * N[a];
              if (fields.acceleration != nullptr)
                acc[i] += (*fields.acceleration)[a][i] * N[a];
            }
        if (body_force != nullptr)
          {
            body_force->vector_value(fv.quadrature_point(q), f_values);
            for (unsigned int i = 0; i < dim; ++i)
              f[i] = factors.load * f_values[i];
          }
        const SymmetricTensor<2, dim> C =
          dealii::symmetrize(dealii::transpose(F) * F);
        SymmetricTensor<2, dim> S;
        SymmetricTensor<4, dim> T;
        material.stress(C, S, T);
        const Tensor<2, dim> P = F * static_cast<Tensor<2, dim>>(S);
        const Tensor<1, dim> A = density * (acc + damping * v - f);

        for (unsigned int i = 0; i < dim; ++i)
          {
            double *r = &R[i * n_s];
            for (unsigned int a = 0; a < n_s; ++a)
              r[a] += (N[a] * A[i] + P[i] * dN[a]) * JxW;
          }
        if (!with_matrix)
          continue;

        // B_{ia} = sym(F^T (e_i x dN_a)) = dE for the variation e_i N_a
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int a = 0; a < n_s; ++a)
            {
              SymmetricTensor<2, dim> b;
              for (unsigned int k = 0; k < dim; ++k)
                for (unsigned int l = k; l < dim; ++l)
                  b[k][l] = 0.5 * (F[i][k] * dN[a][l] + F[i][l] * dN[a][k]);
              B[i * n_s + a]  = b;
              CB[i * n_s + a] = T * b;
            }
        const Tensor<2, dim> Sf = S;
        for (unsigned int b = 0; b < n_s; ++b)
          {
            const Tensor<1, dim> S_dNb = Sf * dN[b];
            for (unsigned int a = 0; a < n_s; ++a)
              {
                const double geo  = factors.cd * (dN[a] * S_dNb);
                const double mass = mass_factor * N[a] * N[b];
                for (unsigned int i = 0; i < dim; ++i)
                  K[((i * n_c + i) * n_s + b) * n_s + a] += (geo + mass) * JxW;
              }
            for (unsigned int j = 0; j < dim; ++j)
              {
                const SymmetricTensor<2, dim> &cb = CB[j * n_s + b];
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    double *k = &K[((i * n_c + j) * n_s + b) * n_s];
                    for (unsigned int a = 0; a < n_s; ++a)
                      k[a] += factors.cd * (B[i * n_s + a] * cb) * JxW;
                  }
              }
          }
      }
  }



  template <int dim>
  std::pair<double, double>
  SolidCellAssembler<dim>::cell_energies(const dealii::FEValues<dim> &fv,
                                         const CellFields &fields) const
  {
    const unsigned int n_s = fv.dofs_per_cell;
    double             W = 0, T = 0;
    for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
      {
        Tensor<2, dim> F;
        Tensor<1, dim> v;
        for (unsigned int i = 0; i < dim; ++i)
          F[i][i] = 1;
        for (unsigned int a = 0; a < n_s; ++a)
          for (unsigned int i = 0; i < dim; ++i)
            {
              for (unsigned int k = 0; k < dim; ++k)
                F[i][k] +=
                  (*fields.displacement)[a][i] * fv.shape_grad(a, q)[k];
              if (fields.velocity != nullptr)
                v[i] += (*fields.velocity)[a][i] * fv.shape_value(a, q);
            }
        W += material.energy(dealii::symmetrize(dealii::transpose(F) * F)) *
             fv.JxW(q);
        T += 0.5 * density * (v * v) * fv.JxW(q);
      }
    return {W, T};
  }



  template class SolidCellAssembler<2>;
  template class SolidCellAssembler<3>;
} // namespace valvefsi
