#include "planner/integrated/occupancy.h"

#include <vector>

#include "core/error.h"
#include "planner/modules/domain_encoding.h"
#include "planner/modules/place_occupancy.h"

namespace attache::integrated {

void add_free_facts(symbolic::Problem& problem, const symbolic::Domain& domain, const Scene& scene,
                    double safety_distance) {
  const int free = domain.find_predicate("free");
  if (free < 0)
    throw Error(ExitCode::DataError,
                domain.file +
                    ": error: --informed needs a domain with (free ?p - place) "
                    "(scenes/domains/manipulation_informed.pddl)");
  const manipulation::DomainEncoding enc(scene);
  const std::vector<bool> is_free = manipulation::free_places(scene, enc, safety_distance);
  for (std::size_t i = 0; i < is_free.size(); ++i) {
    if (!is_free[i]) continue;
    const int object = problem.find_object(enc.places()[i].name);
    if (object < 0) continue;
    symbolic::Atom a;
    a.predicate = free;
    symbolic::Term t;
    t.kind = symbolic::Term::Kind::Object;
    t.name = enc.places()[i].name;
    t.object = object;
    a.args.push_back(t);
    a.where = problem.where;
    problem.init.push_back(std::move(a));
  }
}

}  // namespace attache::integrated
