/* version.h - the program's version, shown by --version and written into output metadata. */
#ifndef MECHANIM_VERSION_H
#define MECHANIM_VERSION_H
#define MECHANIM_VERSION "0.1.0"
#endif
