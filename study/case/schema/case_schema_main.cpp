// tmdfe_case_schema: writes the case format's JSON Schema to stdout (docs/case.schema.json:
//   build/study/case/schema/tmdfe_case_schema > docs/case.schema.json).
#include <exception>
#include <iostream>

#include "case_schema.h"

int main() {
  try {
    std::cout << tmdfe::study::schema::case_schema().dump(2) << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tmdfe_case_schema: " << e.what() << '\n';
    return 3;
  }
}
