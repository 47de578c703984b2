// The renderer's QtTest classes, run in one process under one QGuiApplication (fonts need it).
#include <QGuiApplication>

int runMapRenderTest(int argc, char** argv);
int runPathPlotTest(int argc, char** argv);

int main(int argc, char** argv) {
  QGuiApplication app(argc, argv);
  int failed = runMapRenderTest(argc, argv);
  failed += runPathPlotTest(argc, argv);
  return failed;
}
