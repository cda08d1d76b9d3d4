// The forwarders that load METIS on first use (cli/lazy_libraries.cpp), linked
// into this test as into the ltlc executable (tests/cli/CMakeLists.txt): CHOLMOD's
// METIS and nested-dissection orderings of a grid Laplacian go through them, METIS is
// loaded only then, and the factorization with the ordering they return solves the
// system (the residual is the second opinion; a wrong argument or return value would
// fail CHOLMOD's checks of the permutation or the solve).  NLopt's forwarders are run
// by `ltlc sweep --falsify` (tests/golden/sweep/falsify.run).
#include <gtest/gtest.h>
#include <link.h>

#include <cholmod.h>

#include <cstring>
#include <vector>

namespace {

bool metis_loaded() {
  bool found = false;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, "libmetis") != nullptr)
          *static_cast<bool*>(data) = true;
        return 0;
      },
      &found);
  return found;
}

// Orders, factors and solves the 5-point Laplacian of a k x k grid with `ordering`;
// returns the relative residual of the solve of A x = 1.
double solve_grid(int k, int ordering) {
  cholmod_common c;
  cholmod_start(&c);
  const int n = k * k;
  cholmod_triplet* t = cholmod_allocate_triplet(n, n, 3 * n, 1, CHOLMOD_REAL, &c);
  auto add = [&](int i, int j, double v) {
    static_cast<int*>(t->i)[t->nnz] = i;
    static_cast<int*>(t->j)[t->nnz] = j;
    static_cast<double*>(t->x)[t->nnz] = v;
    ++t->nnz;
  };
  for (int r = 0; r < k; ++r)
    for (int q = 0; q < k; ++q) {
      const int v = r * k + q;
      add(v, v, 4.0);
      if (q + 1 < k) add(v, v + 1, -1.0);
      if (r + 1 < k) add(v, v + k, -1.0);
    }
  cholmod_sparse* a = cholmod_triplet_to_sparse(t, 0, &c);
  c.nmethods = 1;
  c.method[0].ordering = ordering;
  cholmod_factor* l = cholmod_analyze(a, &c);
  EXPECT_NE(l, nullptr);
  EXPECT_EQ(c.status, CHOLMOD_OK);
  double residual = 1.0;
  if (l != nullptr) {
    EXPECT_EQ(l->ordering, ordering);
    std::vector<int> seen(n, 0);
    for (int i = 0; i < n; ++i) {
      const int p = static_cast<int*>(l->Perm)[i];
      EXPECT_TRUE(p >= 0 && p < n) << "Perm[" << i << "] = " << p;
      if (p >= 0 && p < n) ++seen[p];
    }
    for (int i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "vertex " << i;
    EXPECT_TRUE(cholmod_factorize(a, l, &c));
    cholmod_dense* b = cholmod_ones(n, 1, CHOLMOD_REAL, &c);
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, l, b, &c);
    cholmod_dense* r = cholmod_copy_dense(b, &c);
    double minus_one[2] = {-1, 0}, one[2] = {1, 0};
    cholmod_sdmult(a, 0, minus_one, one, x, r, &c);  // r = b - A x
    residual = cholmod_norm_dense(r, 0, &c) / cholmod_norm_dense(b, 0, &c);
    cholmod_free_dense(&r, &c);
    cholmod_free_dense(&x, &c);
    cholmod_free_dense(&b, &c);
  }
  cholmod_free_factor(&l, &c);
  cholmod_free_sparse(&a, &c);
  cholmod_free_triplet(&t, &c);
  cholmod_finish(&c);
  return residual;
}

TEST(LazyLibraries, MetisIsLoadedOnFirstUseAndOrdersCholmod) {
  EXPECT_FALSE(metis_loaded()) << "METIS should not be loaded before its first call";
  EXPECT_LT(solve_grid(30, CHOLMOD_METIS), 1e-12);
  EXPECT_TRUE(metis_loaded());
  // CHOLMOD's own nested dissection bisects with METIS_ComputeVertexSeparator.
  EXPECT_LT(solve_grid(30, CHOLMOD_NESDIS), 1e-12);
}

}  // namespace
