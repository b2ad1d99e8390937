// libFuzzer target: the sweep's text records (work-area rows, a shard's rows.txt and spec), which resume
// and merge read back from disk. Whatever a row parse accepts must survive a write and a re-read.
#include "fuzz_common.h"
#include "lidarbench/class_table.h"
#include "tune/sweep_internal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lb;
  const std::string text = fuzz::textOf(data, size);
  try {
    const tune::SweepRow row = tune::rowFromText(text, "fuzz.row", 2);
    const std::string again = tune::rowToText(row);
    if (tune::rowToText(tune::rowFromText(again, "fuzz.row", 2)) != again) fuzz::finding("row round trip");
  } catch (const lb::Error&) {
  }
  try {
    PluginInfo info;
    info.id = "idler.density";
    info.version = "1.0.0";
    ParameterSpec s;
    s.key = "b_i";
    s.label = "b_i";
    s.type = ParameterSpec::Type::Int;
    s.defaultValue = int64_t(30);
    s.min = 0;
    s.max = 100000;
    info.schema = ParameterSchema({s});
    (void)tune::specFromText(text, "fuzz.spec", info, ClassTable::builtin());
  } catch (const lb::Error&) {
  }
  return 0;
}
