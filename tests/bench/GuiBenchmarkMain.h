#pragma once
// The main() of the GUI benchmarks: they need a display (run them under xvfb-run), the VTK
// surface format and a QApplication before `prepare` opens what they measure.

#include <QVTKOpenGLNativeWidget.h>
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QSurfaceFormat>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "tests/support/TestData.h"

namespace lps::test {

// Milliseconds of wall time (what the user waits) beside the CPU of all the process's threads
// (Mesa's render threads included): `BENCHMARK(...)->Apply(wallAndProcessCpu)`.
inline void wallAndProcessCpu(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
}

inline int runGuiBenchmarks(int argc, char** argv, const char* name,
                            const std::function<bool()>& prepare,
                            const std::function<void()>& finish) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "%s needs a display: run it under xvfb-run\n", name);
    return 1;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  if (!haveSharedData() || !prepare()) {
    std::fprintf(stderr, "%s: could not open %s\n", name, sharedData().c_str());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  finish();
  return 0;
}

}  // namespace lps::test
