// Lowest-order conforming virtual element method for -div(k grad u) = f on the mesh of
// particles and voids (Beirao da Veiga et al. 2013; the matrices of the "hitchhiker's
// guide", 2014; Sutton 2017), one implementation for every diffusion-type effect.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "afpack/mesh/mesh.h"

namespace afpack {

struct Vem_problem {
  std::vector<double> k;                        ///< conductivity per cell (> 0)
  std::function<double(double, double)> f;      ///< source; empty = 0
  std::vector<char> fixed;                      ///< per point: Dirichlet node
  std::vector<double> g;                        ///< per point: its value where fixed
};

struct Vem_solution {
  std::vector<double> u;     ///< per point
  std::vector<Vec2> grad;    ///< per cell: the projection Pi-nabla of grad u (constant)
  long unknowns = 0, nonzeros = 0;
  long triangulated_cells = 0;  ///< sliver cells assembled as linear elements on their triangulation
  std::string solver;        ///< "CHOLMOD supernodal LLT" (or "SimplicialLDLT" without CHOLMOD), or "ConjugateGradient+IncompleteCholesky"
  double residual = 0;       ///< |A u - b| / |b| on the free nodes
  double assembly_s = 0, solve_s = 0;
};

/// Assembles K_E = k_E (Pi*^T G~ Pi* + (I - Pi)^T (I - Pi)) per cell (a cell whose
/// projector is ill-conditioned, a sliver void: linear elements on its triangulation), the load from
/// the projected basis against f (6-point quadrature on the cell's signed fan, exact for
/// any simple cell), eliminates the Dirichlet nodes and solves. Above `direct_limit`
/// unknowns, preconditioned CG. Throws Input_error naming the cell for a cell that
/// cannot be solved on (zero area), or when no node is fixed.
Vem_solution solve_vem(const Mesh& m, const Vem_problem& p, long direct_limit = 3000000);

/// L2 norm of u - Pi u_h and H1 seminorm of grad u - grad Pi u_h, summed over cells
/// (the same quadrature).
void vem_errors(const Mesh& m, const Vem_solution& s, const std::function<double(double, double)>& u,
                const std::function<Vec2(double, double)>& grad_u, double& l2, double& h1);

}  // namespace afpack
