// The paper's tables, built in: assets/presets/reacher_table1.json and table_tennis_table2.json
// (their rows' "paper" numbers), copied at assembly time by .incbin like the font, so that
// `figures --sweep` finds them wherever the binary runs. ES_PAPER_TABLE1 and ES_PAPER_TABLE2 are
// set by ui/CMakeLists.txt, which also makes this object depend on both files.
#include <string_view>

asm(".section .rodata\n"
    "es_paper_table1_begin:\n"
    ".incbin \"" ES_PAPER_TABLE1
    "\"\n"
    "es_paper_table1_end:\n"
    "es_paper_table2_begin:\n"
    ".incbin \"" ES_PAPER_TABLE2
    "\"\n"
    "es_paper_table2_end:\n"
    ".previous\n");

extern "C" const char es_paper_table1_begin[];
extern "C" const char es_paper_table1_end[];
extern "C" const char es_paper_table2_begin[];
extern "C" const char es_paper_table2_end[];

namespace es::ui {
std::string_view paper_table1_json() {
  return {es_paper_table1_begin, static_cast<std::size_t>(es_paper_table1_end - es_paper_table1_begin)};
}
std::string_view paper_table2_json() {
  return {es_paper_table2_begin, static_cast<std::size_t>(es_paper_table2_end - es_paper_table2_begin)};
}
}  // namespace es::ui
