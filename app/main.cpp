// tcvol: thin main; everything happens in runMain (app/commands.cpp).
#include "app/commands.h"
#ifdef TCVOL_HAVE_UI
#include "app/view_options.h"
#include "ui/viewer.h"
#endif

int main(int argc, char** argv) {
#ifdef TCVOL_HAVE_UI
  tcvol::setViewerMain(&tcvol::runViewer);
#endif
  return tcvol::runMain(argc, argv);
}
