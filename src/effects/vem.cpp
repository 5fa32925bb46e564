#include "afpack/effects/vem.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef AFPACK_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "afpack/core/error.h"
#include "afpack/mesh/refine.h"

namespace afpack {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Strang-Fix / Dunavant degree-4 rule on the reference triangle: barycentrics, weight.
struct Qp {
  double a, b, w;
};
const Qp quad6[6] = {{0.445948490915965, 0.445948490915965, 0.223381589678011},
                     {0.445948490915965, 0.108103018168070, 0.223381589678011},
                     {0.108103018168070, 0.445948490915965, 0.223381589678011},
                     {0.091576213509771, 0.091576213509771, 0.109951743655322},
                     {0.091576213509771, 0.816847572980459, 0.109951743655322},
                     {0.816847572980459, 0.091576213509771, 0.109951743655322}};

// The cell's local element: centre, diameter, Pi* (3 x n) and the vertices.
struct Element {
  Vec2 c;
  double h = 0;
  Eigen::MatrixXd pis;  // Pi* in the scaled monomials {1, (x - cx)/h, (y - cy)/h}
  std::vector<Vec2> v;
};

// A cell with more vertices than this (a void along a boundary finer than the particles)
// is assembled as linear elements on its triangulation: the virtual element couples every
// pair of its vertices, n^2 entries and n^3 work (a void along a 20 000-vertex ring asked
// for 7 GB and did not finish), where the triangles couple each vertex to its few
// neighbours.
constexpr std::size_t max_vem_vertices = 64;

Element element(const Mesh& m, std::size_t cell) {
  Element e;
  const std::size_t n = m.cell_size(cell);
  e.v.resize(n);
  for (std::size_t i = 0; i < n; ++i) e.v[i] = m.points[m.cell(cell)[i]], e.c = e.c + e.v[i];
  e.c = (1.0 / static_cast<double>(n)) * e.c;
  if (n <= max_vem_vertices) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) e.h = std::max(e.h, norm(e.v[i] - e.v[j]));
  } else {  // the bounding box's diagonal, within sqrt 2 of the diameter (only a scale here)
    Vec2 lo = e.v[0], hi = e.v[0];
    for (const Vec2& q : e.v) lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)}, hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    e.h = norm(hi - lo);
  }
  if (!(m.area[cell] > 0) || !(e.h > 0))
    throw Input_error("mesh: cell " + std::to_string(cell) + " (" + (m.kind[cell] == Mesh::particle ? "particle " + std::to_string(cell) : "void " + std::to_string(cell - m.particles)) +
                      ") has zero area: the diffusion problem cannot be solved on it");
  Eigen::MatrixXd D(n, 3), B(3, n);
  for (std::size_t i = 0; i < n; ++i) {
    D(i, 0) = 1, D(i, 1) = (e.v[i].x - e.c.x) / e.h, D(i, 2) = (e.v[i].y - e.c.y) / e.h;
    const Vec2 next = e.v[(i + 1) % n], prev = e.v[(i + n - 1) % n];
    B(0, i) = 1.0 / static_cast<double>(n);
    B(1, i) = (next.y - prev.y) / (2 * e.h);  // boundary integral of phi_i grad m (Sutton Eq. 14)
    B(2, i) = (prev.x - next.x) / (2 * e.h);
  }
  const Eigen::Matrix3d G = B * D;
  e.pis = G.partialPivLu().solve(B);
  return e;
}

// Calls q(x, y, weight) for the quadrature points of the cell's signed fan from its
// centre (a signed decomposition: exact integration for any simple polygon).
template <class F>
void for_quadrature(const Element& e, F&& q) {
  const std::size_t n = e.v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = e.c, b = e.v[i], c = e.v[(i + 1) % n];
    const double area = 0.5 * cross(b - a, c - a);
    for (const Qp& p : quad6) {
      const double l0 = 1 - p.a - p.b;
      q(l0 * a.x + p.a * b.x + p.b * c.x, l0 * a.y + p.a * b.y + p.b * c.y, p.w * area);
    }
  }
}

// A cell whose projector is ill-conditioned (a sliver void between two particles a
// hair apart: |Pi| grows like h^2 / area) makes the dofi-dofi stabilization
// (I - Pi)^T (I - Pi) grow like its square, 1e20 where the consistency part, the
// physical conductance across the gap, is 1e10: the global matrix then loses its
// definiteness to rounding. Such a cell is assembled as linear elements on a
// triangulation of itself (its own vertices: the same unknowns; conforming and exact
// on linear fields, so the patch test still holds). Elsewhere |Pi| is O(1) (n = 3: 1).
constexpr double max_projector = 1e3;

// Linear elements on the triangles (indices into the cell's vertices): add(i, j, K_ij)
// and add_load(i, f_i) for each triangle's entries.
template <class Add, class Load>
void linear_on_triangles(const Element& e, const std::vector<std::array<int, 3>>& tris, double k,
                         const std::function<double(double, double)>& f, Add&& add, Load&& add_load) {
  for (const auto& t : tris) {
    const Vec2 p[3] = {e.v[t[0]], e.v[t[1]], e.v[t[2]]};
    const double a2 = cross(p[1] - p[0], p[2] - p[0]);  // twice the area (CCW: > 0)
    Vec2 g[3];  // the barycentric coordinates' gradients
    for (int i = 0; i < 3; ++i) {
      const Vec2 d = p[(i + 2) % 3] - p[(i + 1) % 3];
      g[i] = (1.0 / a2) * Vec2{-d.y, d.x};
    }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) add(t[i], t[j], k * 0.5 * a2 * dot(g[i], g[j]));
    if (f)
      for (const Qp& q : quad6) {
        const double l[3] = {1 - q.a - q.b, q.a, q.b};
        const Vec2 x = l[0] * p[0] + l[1] * p[1] + l[2] * p[2];
        const double fx = f(x.x, x.y) * q.w * 0.5 * a2;
        for (int i = 0; i < 3; ++i) add_load(t[i], fx * l[i]);
      }
  }
}

}  // namespace

Vem_solution solve_vem(const Mesh& m, const Vem_problem& p, long direct_limit) {
  const auto t0 = std::chrono::steady_clock::now();
  Vem_solution s;
  const std::size_t np = m.points.size();
  std::vector<long> dof(np, -1);
  for (std::size_t i = 0; i < np; ++i)
    if (!p.fixed[i]) dof[i] = s.unknowns++;
  if (s.unknowns == static_cast<long>(np)) throw Input_error("diffusion: no Dirichlet node: the problem has no unique solution");
  // The sparsity pattern first, from the cells around each free node (no triplet list:
  // at 7e5 unknowns that list was 2e7 entries and a third of the assembly time).
  const std::size_t nc = m.cells();
  std::vector<std::uint32_t> cell_first(np + 1, 0), cells_of, local_of;  // local_of: the node's index in the cell
  for (std::uint32_t v : m.cell_verts) ++cell_first[v + 1];
  for (std::size_t i = 0; i < np; ++i) cell_first[i + 1] += cell_first[i];
  cells_of.resize(m.cell_verts.size());
  local_of.resize(m.cell_verts.size());
  {
    std::vector<std::uint32_t> fill(cell_first.begin(), cell_first.end() - 1);
    for (std::size_t c = 0; c < nc; ++c)
      for (std::size_t i = 0; i < m.cell_size(c); ++i) {
        const std::uint32_t k = fill[m.cell(c)[i]]++;
        cells_of[k] = static_cast<std::uint32_t>(c);
        local_of[k] = static_cast<std::uint32_t>(i);
      }
  }
  // The cells with more than max_vem_vertices: their triangles, and per vertex its
  // neighbours along them (CSR over the cell's vertices), for the pattern.
  struct Big_cell {
    std::vector<std::array<int, 3>> tris;
    std::vector<int> first, nbr;
  };
  std::vector<Big_cell> big;
  std::vector<int> big_of(nc, -1);  // per cell: its index in `big`, or -1
  for (std::size_t c = 0; c < nc; ++c) {
    const std::size_t n = m.cell_size(c);
    if (n <= max_vem_vertices) continue;
    big_of[c] = static_cast<int>(big.size());
    Big_cell& bc = big.emplace_back();
    bc.tris = cell_triangles(m, c);
    bc.first.assign(n + 1, 0);
    for (const auto& t : bc.tris)
      for (int a : t) bc.first[a + 1] += 2;
    for (std::size_t i = 0; i < n; ++i) bc.first[i + 1] += bc.first[i];
    bc.nbr.resize(bc.first[n]);
    std::vector<int> fill(bc.first.begin(), bc.first.end() - 1);
    for (const auto& t : bc.tris)
      for (int a = 0; a < 3; ++a) bc.nbr[fill[t[a]]++] = t[(a + 1) % 3], bc.nbr[fill[t[a]]++] = t[(a + 2) % 3];
  }
  Eigen::SparseMatrix<double> A(s.unknowns, s.unknowns);  // column-major; symmetric, so rows = columns
  {
    std::vector<int> outer(static_cast<std::size_t>(s.unknowns) + 1, 0), inner;
    std::vector<int> row;
    for (std::size_t i = 0; i < np; ++i) {
      if (dof[i] < 0) continue;
      row.clear();
      row.push_back(static_cast<int>(dof[i]));
      for (std::uint32_t k = cell_first[i]; k < cell_first[i + 1]; ++k) {
        const std::uint32_t c = cells_of[k];
        auto couple = [&](std::size_t j) {
          if (dof[m.cell(c)[j]] >= 0) row.push_back(static_cast<int>(dof[m.cell(c)[j]]));
        };
        if (big_of[c] >= 0) {
          const Big_cell& bc = big[big_of[c]];
          for (int a = bc.first[local_of[k]]; a < bc.first[local_of[k] + 1]; ++a) couple(static_cast<std::size_t>(bc.nbr[a]));
        } else {
          for (std::size_t j = 0; j < m.cell_size(c); ++j) couple(j);
        }
      }
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      inner.insert(inner.end(), row.begin(), row.end());
      outer[dof[i] + 1] = static_cast<int>(inner.size());
    }
    A.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), A.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), A.innerIndexPtr());
    std::fill(A.valuePtr(), A.valuePtr() + inner.size(), 0.0);
  }
  auto entry = [&](long r, long q) -> double& {  // column r, row q
    const int* b = A.innerIndexPtr() + A.outerIndexPtr()[r];
    const int* e = A.innerIndexPtr() + A.outerIndexPtr()[r + 1];
    return A.valuePtr()[std::lower_bound(b, e, static_cast<int>(q)) - A.innerIndexPtr()];
  };
  Eigen::VectorXd b = Eigen::VectorXd::Zero(s.unknowns);
  s.grad.resize(nc);
  std::vector<Vec2> grad_rows(m.cell_verts.size());  // per cell vertex: (Pi*(1, i), Pi*(2, i)) / h
  for (std::size_t c = 0; c < nc; ++c) {
    const Element e = element(m, c);
    const std::size_t n = e.v.size();
    for (std::size_t i = 0; i < n; ++i) grad_rows[m.cell_first[c] + i] = {e.pis(1, i) / e.h, e.pis(2, i) / e.h};
    const std::uint32_t* ids = m.cell(c);
    // Entry (i, j) of the cell's matrix, and entry i of its load, into the system.
    auto add = [&](std::size_t i, std::size_t j, double v) {
      const long r = dof[ids[i]];
      if (r < 0) return;
      const long q = dof[ids[j]];
      if (q >= 0) entry(r, q) += v;
      else b[r] -= v * p.g[ids[j]];
    };
    auto add_load = [&](std::size_t i, double v) {
      if (dof[ids[i]] >= 0) b[dof[ids[i]]] += v;
    };
    if (big_of[c] >= 0) {  // many vertices (see max_vem_vertices)
      linear_on_triangles(e, big[big_of[c]].tris, p.k[c], p.f, add, add_load);
      ++s.triangulated_cells;
      continue;
    }
    Eigen::MatrixXd D(n, 3);
    for (std::size_t i = 0; i < n; ++i) D(i, 0) = 1, D(i, 1) = (e.v[i].x - e.c.x) / e.h, D(i, 2) = (e.v[i].y - e.c.y) / e.h;
    Eigen::Matrix3d Gt = Eigen::Matrix3d::Zero();
    // G~ = G with its first row zeroed: the gradient part of G, (grad m_a, grad m_b) |E| / h^2.
    Gt(1, 1) = Gt(2, 2) = m.area[c] / (e.h * e.h);
    const Eigen::MatrixXd Pi = D * e.pis;
    if (n > 3 && Pi.cwiseAbs().maxCoeff() > max_projector) {
      linear_on_triangles(e, cell_triangles(m, c), p.k[c], p.f, add, add_load);
      ++s.triangulated_cells;
      continue;
    }
    const Eigen::MatrixXd IP = Eigen::MatrixXd::Identity(n, n) - Pi;
    const Eigen::MatrixXd K = p.k[c] * (e.pis.transpose() * Gt * e.pis + IP.transpose() * IP);
    Eigen::VectorXd load = Eigen::VectorXd::Zero(n);
    if (p.f)
      for_quadrature(e, [&](double x, double y, double w) {
        const double fx = p.f(x, y) * w, mx = (x - e.c.x) / e.h, my = (y - e.c.y) / e.h;
        for (std::size_t i = 0; i < n; ++i) load[i] += fx * (e.pis(0, i) + e.pis(1, i) * mx + e.pis(2, i) * my);
      });
    for (std::size_t i = 0; i < n; ++i) {
      add_load(i, load[i]);
      for (std::size_t j = 0; j < n; ++j) add(i, j, K(i, j));
    }
  }
  s.nonzeros = A.nonZeros();
  s.assembly_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.unknowns);
  if (s.unknowns == 0) {
    s.solver = "none (every node fixed)";
  } else if (s.unknowns <= direct_limit) {
#ifdef AFPACK_HAVE_CHOLMOD
    // Supernodal Cholesky: 20x faster than SimplicialLDLT at 7e5 unknowns (README).
    s.solver = "CHOLMOD supernodal LLT";
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
    // AMD only: CHOLMOD's default also tries METIS when AMD's fill looks high, which on
    // these meshes cost 8 s of analysis at 7e5 unknowns to save 1.5 s of factorisation.
    llt.cholmod().nmethods = 1;
    llt.cholmod().method[0].ordering = CHOLMOD_AMD;
    llt.compute(A);
    if (llt.info() != Eigen::Success) throw Input_error("diffusion: the stiffness matrix is not positive definite");
    x = llt.solve(b);
#else
    s.solver = "SimplicialLDLT";
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success) throw Input_error("diffusion: the stiffness matrix is not positive definite");
    x = ldlt.solve(b);
#endif
  } else {
    s.solver = "ConjugateGradient+IncompleteCholesky";
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
    cg.setTolerance(1e-12);
    cg.compute(A);
    x = cg.solve(b);
  }
  s.solve_s = seconds_since(t1);
  const double bn = b.norm();
  s.residual = bn > 0 ? (A * x - b).norm() / bn : (A * x - b).norm();
  s.u.resize(np);
  for (std::size_t i = 0; i < np; ++i) s.u[i] = dof[i] >= 0 ? x[dof[i]] : p.g[i];
  // Pi-nabla of grad u per cell from the gradient rows of Pi* kept at assembly.
  for (std::size_t c = 0; c < m.cells(); ++c) {
    Vec2 g;
    for (std::uint32_t i = m.cell_first[c]; i < m.cell_first[c + 1]; ++i) g = g + s.u[m.cell_verts[i]] * grad_rows[i];
    s.grad[c] = g;
  }
  return s;
}

void vem_errors(const Mesh& m, const Vem_solution& s, const std::function<double(double, double)>& u,
                const std::function<Vec2(double, double)>& grad_u, double& l2, double& h1) {
  double e0 = 0, e1 = 0;
  for (std::size_t c = 0; c < m.cells(); ++c) {
    const Element e = element(m, c);
    Eigen::VectorXd ue(e.v.size());
    for (std::size_t i = 0; i < e.v.size(); ++i) ue[i] = s.u[m.cell(c)[i]];
    const Eigen::Vector3d a = e.pis * ue;
    for_quadrature(e, [&](double x, double y, double w) {
      const double ph = a[0] + a[1] * (x - e.c.x) / e.h + a[2] * (y - e.c.y) / e.h;
      const Vec2 gu = grad_u(x, y), gh{a[1] / e.h, a[2] / e.h};
      e0 += w * (u(x, y) - ph) * (u(x, y) - ph);
      e1 += w * norm2(gu - gh);
    });
  }
  l2 = std::sqrt(std::max(0.0, e0));
  h1 = std::sqrt(std::max(0.0, e1));
}

}  // namespace afpack
