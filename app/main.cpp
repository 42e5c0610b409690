// tcvol: thin main; everything happens in runMain (app/commands.cpp).
#include "app/commands.h"

int main(int argc, char** argv) { return tcvol::runMain(argc, argv); }
