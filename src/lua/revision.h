/* revision.h: the source revision the build was made from (`git describe` at
 * build time, "unknown" without git), defined in the generated
 * build/generated/revision.c (cmake/revision.cmake); core.revision in Lua. */
#ifndef HYD_REVISION_H
#define HYD_REVISION_H

extern const char hyd_source_revision[];

#endif
