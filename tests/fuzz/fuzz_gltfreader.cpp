// libFuzzer target for the glTF reader (readGltf: the GLB container, tinygltf's JSON parse, the
// accessor checks, the node graph, skins and animation, Marionette's project data). Every input
// must either be refused with an error naming the file and a reason, leaving the output
// untouched, or be read; a document read must write as .glb and read back to the same document
// (Document::fingerprint). Any violation aborts, which libFuzzer reports. External files are
// never opened (the target reads bytes only).
//
// Build: tests/fuzz/CMakeLists.txt (clang++ -fsanitize=fuzzer,address,undefined).
// Run:   build/<dir>/tests/fuzz/clang/fuzz_gltfreader NEW_CORPUS_DIR tests/fuzz/corpus/gltf

#include "model/document.h"
#include "model/documentcontent.h"
#include "model/io/gltfreader.h"
#include "model/io/gltfwriter.h"

#include <QByteArray>
#include <QStringList>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

using namespace marionette;

namespace {

[[noreturn]] void die(const char *what, const QString &detail = QString())
{
    std::fprintf(stderr, "fuzz_gltfreader: %s %s\n", what, qPrintable(detail));
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QByteArray bytes =
        QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size));
    const QString name = QStringLiteral("/nonexistent/fuzz.gltf");
    GltfReadOptions options;
    options.externalFiles = false;
    DocumentContent content;
    const QByteArray empty = Document::fingerprint(content);
    IoError error;
    QStringList warnings;
    if (!readGltf(bytes, name, options, &content, &error, &warnings)) {
        if (error.file != name || error.reason.isEmpty())
            die("incomplete error:", error.message());
        if (Document::fingerprint(content) != empty)
            die("a failed read changed its output");
        return 0;
    }
    GltfOutput output;
    QString problem;
    if (!writeGltf(content, {}, &output, &problem, nullptr))
        die("read but not writable:", problem);
    DocumentContent again;
    if (!readGltf(output.main, name, options, &again, &error, nullptr))
        die("written file refused:", error.message());
    if (Document::fingerprint(again) != Document::fingerprint(content))
        die("write → read changed the document");
    return 0;
}
