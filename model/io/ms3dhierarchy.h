#pragma once

#include "model/io/ioerror.h"
#include "model/io/ms3dfile.h"

#include <QList>
#include <QStringList>

namespace marionette {

/// Resolves each joint's parent name to an index: exact name first (the first joint bearing
/// it), then case-insensitively (MM3D's rule). An empty parent name is a root. A name that
/// matches no joint is NOT an error: the joint becomes a root and a warning
/// "joint 'X': parent 'none' not found; treated as a root" is appended (the real sample
/// h3dview_bonesgroup has one). A cycle (including a joint that is its own parent) fails
/// with an IoError in section "joints" at the record offset of the lowest-index joint on the
/// cycle. Parents need not precede their children. On success *parents (if given) holds one
/// index per joint, -1 for roots. error and warnings may be null.
bool resolveMs3dParents(const Ms3dFile &file, const QString &fileNameForMessages,
                        QList<int> *parents, IoError *error, QStringList *warnings);

} // namespace marionette
