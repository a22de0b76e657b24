// The case registry: one row a case. The accessors are defined in the case
// files (sph/cases/<name>.cpp); the names here are the `case:` values.
#include "sph/case.hpp"

#include <iterator>
#include <stdexcept>

namespace sph {

const Case& poiseuille_case();
const Case& couette_case();
const Case& cylinder_lattice_case();
const Case& taylor_green_case();
const Case& cavity_case();
const Case& custom_case();

namespace {

struct Registered {
  const char* name;
  CaseKind kind;
  const Case& (*get)();
};

const Registered kCases[] = {
    {"poiseuille", CaseKind::Poiseuille, poiseuille_case},
    {"couette", CaseKind::Couette, couette_case},
    {"cylinder_lattice", CaseKind::CylinderLattice, cylinder_lattice_case},
    {"taylor_green", CaseKind::TaylorGreen, taylor_green_case},
    {"cavity", CaseKind::Cavity, cavity_case},
    {"custom", CaseKind::Custom, custom_case},
};
static_assert(std::size(kCases) == kCaseKinds, "every CaseKind needs a row in kCases");

}  // namespace

const Case& case_of(CaseKind kind) {
  for (const Registered& r : kCases)
    if (r.kind == kind) return r.get();
  throw std::logic_error("case kind without a registered case");
}

}  // namespace sph

namespace schema {
const std::vector<std::pair<const char*, sph::CaseKind>>& EnumNames<sph::CaseKind>::list() {
  static const std::vector<std::pair<const char*, sph::CaseKind>> names = [] {
    std::vector<std::pair<const char*, sph::CaseKind>> out;
    for (const auto& r : sph::kCases) out.emplace_back(r.name, r.kind);
    return out;
  }();
  return names;
}
}  // namespace schema
