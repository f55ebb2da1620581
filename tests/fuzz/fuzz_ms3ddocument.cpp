// libFuzzer target for MS3D files through the document (issue 10 §4: lossless means the same
// file). Every input the raw reader accepts is converted to a document; the document either
// saves, or ms3dFitProblems() names why not; and a save of what was read gives the raw writer's
// bytes for the same file (which differ from the input only in the fields ms3d-projects.md
// lists as garbage or recomputed), except where the read said it changed something (joint
// names made unique, a parent matched ignoring case) or the file carries Marionette's block
// (re-encoded from the document). Any violation aborts.

#include "fuzzutil.h"

#include "model/documentcontent.h"
#include "model/io/ms3dconversion.h"
#include "model/io/ms3dfit.h"
#include "model/io/ms3dreader.h"
#include "model/io/ms3dwriter.h"

#include <cstdint>

using namespace marionette;

namespace {
const char *const kTarget = "fuzz_ms3ddocument";
}

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    fuzzutil::ensureApplication();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    const QString name = QStringLiteral("fuzz.ms3d");
    Ms3dFile file;
    IoError error;
    if (!readMs3d(bytes, name, &file, &error, nullptr))
        return 0; // the raw reader's own target checks its errors
    DocumentContent content;
    QStringList warnings;
    if (!ms3dToContent(file, name, &content, &error, &warnings)) {
        if (error.file != name || error.reason.isEmpty())
            fuzzutil::die(kTarget, "incomplete error:", error.message());
        return 0;
    }
    Ms3dFile written;
    QString problem;
    QStringList writeWarnings;
    if (!contentToMs3d(content, &written, &problem, &writeWarnings)) {
        if (ms3dFitProblems(content).empty())
            fuzzutil::die(kTarget, "refused to save, but no fit problem is listed:", problem);
        return 0;
    }
    const QByteArray saved = writeMs3d(written);
    if (saved.isEmpty())
        fuzzutil::die(kTarget, "converted file not writable");
    const QString said = warnings.join(QLatin1Char(' ')) + writeWarnings.join(QLatin1Char(' '));
    if (file.comments.modelComment.contains("-----BEGIN MARIONETTE") ||
        said.contains(QLatin1String("ignoring case")) || said.contains(QLatin1String("unique")) ||
        said.contains(QLatin1String("names cut")) || said.contains(QLatin1String("rebuilt")) ||
        said.contains(QLatin1String("reordered")) ||
        said.contains(QLatin1String("saved as a root")))
        return 0;
    const QByteArray expected = writeMs3d(file);
    if (expected.isEmpty())
        return 0; // the raw writer refuses it (a 32-byte name): nothing to compare with
    if (saved != expected) {
        qsizetype i = 0;
        while (i < saved.size() && i < expected.size() && saved[i] == expected[i])
            ++i;
        fuzzutil::die(kTarget, "an unchanged file was not written back byte for byte, at byte",
                      QString::number(i));
    }
    return 0;
}
