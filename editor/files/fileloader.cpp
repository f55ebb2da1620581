#include "editor/files/fileloader.h"

#include "model/io/formatregistry.h"

#include "editor/application/progressrunner.h"

namespace marionette {

namespace {

FileLoader::ReadFunction &readFunction()
{
    static FileLoader::ReadFunction function;
    return function;
}

} // namespace

void FileLoader::setReadFunctionForTests(ReadFunction read)
{
    readFunction() = std::move(read);
}

FileLoader::Result FileLoader::read(const QString &path, QWidget *progressParent,
                                    const QString &label)
{
    const ReadFunction readFile =
        readFunction() ? readFunction() : ReadFunction(&FormatRegistry::readFile);
    Result result;
    ProgressRunner::run(
        [&](ProgressRunner::Progress &progress) {
            ReadOptions options;
            options.cancel = &progress.cancel;
            options.progress = [&progress](int percent) { progress.percent.store(percent); };
            options.notes = &result.notes;
            result.ok =
                readFile(path, result.content.get(), &result.error, &result.warnings, options);
            result.cancelled = !result.ok && progress.cancel.load();
        },
        progressParent, label);
    return result;
}

} // namespace marionette
