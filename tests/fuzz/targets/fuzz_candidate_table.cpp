// The candidate table of a pseudo-label set (sequences/NN/candidates.csv), columns found by
// their header names.

#include "model/curation/CandidateTable.h"
#include "tests/fuzz/FuzzTarget.h"

namespace lps::fuzz {
namespace {

ParseOutcome parse(const std::string& bytes) {
  return outcomeOf(parseCandidateTable(bytes, "fuzz.csv"));
}

std::vector<Seed> seeds() {
  MutationOptions o;
  o.text = true;
  o.tokens = {",", ",,", "scan,instance_id", "\"", "-0", "1e9999"};
  const std::string table =
      "scan,instance_id,class,raw_class,learning_class,score,points,mean_confidence,status\n"
      "000000,1,car,10,1,0.93,80,0.5,kept\n"
      "000000,2,person,30,6,0.41,30,0.25,below_p_limit\n"
      "000001,1,car,10,1,0.88,60,0.75,kept\n";
  const std::string minimal =
      "points,score,learning_class,raw_class,class,instance_id,scan\n12,0.5,2,11,bicycle,3,000004";
  return {{"four_rows", table, o}, {"reordered_no_newline", minimal, o}};
}

}  // namespace

LPS_FUZZ_TARGET(CandidateTable, parse, seeds)

}  // namespace lps::fuzz
