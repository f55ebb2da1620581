// libFuzzer target for the raw MS3D reader. Every input must either be refused with a complete
// IoError (file, section, offset inside the input, reason) or be read; a read structure must
// write (unless a name fills its whole 32-byte field, which the writer refuses rather than
// truncates), read back to the same structure up to what the writer normalises, and writing
// that again must give the same bytes. Any violation aborts, which libFuzzer reports.
//
// Build: tests/fuzz/CMakeLists.txt (clang++ -fsanitize=fuzzer,address,undefined).
// Run:   build/<dir>/tests/fuzz/clang/fuzz_ms3dreader NEW_CORPUS_DIR ../shared/testdata/ms3d

#include "model/io/ms3dreader.h"
#include "model/io/ms3dsamplegenerator.h"
#include "model/io/ms3dweights.h"
#include "model/io/ms3dwriter.h"
#include "tests/io/ms3dnormalized.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QStringList>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using namespace marionette;

namespace {

[[noreturn]] void die(const char *what, const QString &detail = QString())
{
    std::fprintf(stderr, "fuzz_ms3dreader: %s %s\n", what, qPrintable(detail));
    std::abort();
}

} // namespace

/// With MARIONETTE_FUZZ_SEED_DIR=DIR set, writes a few small generated models into DIR before
/// fuzzing starts, so a run needs no sample files (the CTest smoke run uses this).
extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    const QByteArray dir = qgetenv("MARIONETTE_FUZZ_SEED_DIR");
    if (dir.isEmpty())
        return 0;
    struct Seed
    {
        const char *name;
        int rings, segments, joints, groups, materials;
        bool comments;
    };
    const Seed seeds[] = {{"torus_4x3_j3", 4, 3, 3, 2, 2, true},
                          {"torus_3x3_j0", 3, 3, 0, 1, 0, false},
                          {"torus_6x4_j8", 6, 4, 8, 3, 1, true},
                          {"torus_3x3_j2_nocomments", 3, 3, 2, 1, 1, false}};
    for (const Seed &s : seeds) {
        Ms3dSampleOptions options;
        options.rings = s.rings;
        options.segments = s.segments;
        options.joints = s.joints;
        options.groups = s.groups;
        options.materials = s.materials;
        options.comments = s.comments;
        options.keysPerJoint = 3;
        QFile file(QDir(QString::fromLocal8Bit(dir)).filePath(QString::fromLatin1(s.name)));
        if (file.open(QIODevice::WriteOnly))
            file.write(writeMs3d(generateMs3dSample(options)));
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    const QString name = QStringLiteral("fuzz.ms3d");
    Ms3dFile file;
    IoError error;
    QStringList warnings;
    if (!readMs3d(bytes, name, &file, &error, &warnings)) {
        if (error.file != name || error.section.isEmpty() || error.offset < 0 ||
            error.offset > qint64(size) || error.reason.isEmpty())
            die("incomplete error:", error.message());
        if (!(file == Ms3dFile()))
            die("a failed read changed its output");
        return 0;
    }
    QStringList writeWarnings;
    const QByteArray written = writeMs3d(file, {}, &writeWarnings);
    if (written.isEmpty()) {
        if (writeWarnings.isEmpty() ||
            !writeWarnings.first().contains(QStringLiteral("bytes long")))
            die("read but not writable:", writeWarnings.join(QLatin1Char(' ')));
        return 0;
    }
    Ms3dFile again;
    if (!readMs3d(written, name, &again, &error, nullptr))
        die("written file refused:", error.message());
    if (!(again == ms3dtest::normalized(file)))
        die("write → read changed the structure");
    if (writeMs3d(again) != written)
        die("write → read → write is not a fixed point");
    // The compatible export must be readable too.
    const QByteArray compatible = writeMs3d(file, Ms3dWriteOptions{true}, nullptr);
    Ms3dFile compatibleBack;
    if (!readMs3d(compatible, name, &compatibleBack, &error, nullptr))
        die("compatible export refused:", error.message());
    return 0;
}
