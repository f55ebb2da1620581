#include "editor/files/filecontroller.h"

#include "editor/application/editorstate.h"
#include "editor/application/userprompts.h"
#include "editor/files/autosave.h"
#include "editor/files/fileloader.h"
#include "editor/files/recentfiles.h"
#include "editor/files/referenceplacement.h"

#include "model/commands/addreferenceimagecommand.h"
#include "model/commands/fittoms3dcommand.h"
#include "model/commands/importmeshcommand.h"
#include "model/document.h"
#include "model/io/formatregistry.h"
#include "model/io/ms3dfit.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QLocale>
#include <QSettings>
#include <QUndoStack>
#include <QWidget>

namespace marionette {

namespace {

const char *const kLastDirectoryKey = "lastDirectory";

bool isImageFile(const QString &path)
{
    const QByteArray suffix = QFileInfo(path).suffix().toLower().toLatin1();
    return QImageReader::supportedImageFormats().contains(suffix);
}

bool isProjectFile(const QString &path)
{
    const FileFormat *format = FormatRegistry::instance().formatForPath(path, FileFormat::Read);
    return format && format->can(FileFormat::Project) && format->can(FileFormat::Write);
}

} // namespace

FileController::FileController(Document *document, EditorState *state, UserPrompts *prompts,
                               RecentFiles *recent, Autosave *autosave, QWidget *window)
    : QObject(window), m_document(document), m_state(state), m_prompts(prompts), m_recent(recent),
      m_autosave(autosave), m_window(window)
{}

QString FileController::documentName() const
{
    if (m_document->filePath().isEmpty())
        return tr("Untitled");
    return QFileInfo(m_document->filePath()).fileName();
}

QString FileController::lastDirectory() const
{
    const QString dir = QSettings().value(QLatin1String(kLastDirectoryKey)).toString();
    return dir.isEmpty() || !QFileInfo(dir).isDir() ? QDir::homePath() : dir;
}

void FileController::rememberDirectory(const QString &path)
{
    QSettings().setValue(QLatin1String(kLastDirectoryKey), QFileInfo(path).absolutePath());
}

bool FileController::maybeSave()
{
    if (!m_document->isModified())
        return true;
    const int answer = m_prompts->ask(
        tr("Unsaved Changes"),
        tr("The project %1 has unsaved changes. Save them first?").arg(documentName()),
        {tr("Save"), tr("Discard Changes")});
    if (answer == 0)
        return save();
    return answer == 1;
}

bool FileController::newDocument()
{
    if (!maybeSave())
        return false;
    m_state->clearSelection();
    m_document->resetContent(DocumentContent{});
    m_suggestedName.clear();
    Q_EMIT statusMessage(tr("New project"));
    return true;
}

bool FileController::readInto(const QString &path, const QString &label,
                              std::unique_ptr<DocumentContent> *out)
{
    const QString fileName = QFileInfo(path).fileName();
    FileLoader::Result result = FileLoader::read(path, m_window, label);
    if (result.cancelled) {
        Q_EMIT statusMessage(tr("Reading %1 cancelled").arg(fileName));
        return false;
    }
    if (!result.ok) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Read File"),
                           tr("Marionette cannot read %1.\n\n%2")
                               .arg(QDir::toNativeSeparators(path), result.error.message()));
        return false;
    }
    showWarnings(path, result.warnings);
    // Normal import steps (quads split, names made MS3D-safe) are not worth a dialog: they go
    // with the "Opened"/"Imported" line in the status bar.
    m_lastNotes = result.notes;
    *out = std::move(result.content);
    return true;
}

QString FileController::withNotes(const QString &message) const
{
    if (m_lastNotes.isEmpty())
        return message;
    return tr("%1 (%2)").arg(message, m_lastNotes.join(QStringLiteral("; ")));
}

void FileController::showWarnings(const QString &path, const QStringList &warnings)
{
    if (warnings.isEmpty())
        return;
    m_prompts->message(UserPrompts::Severity::Warning, tr("Read with Warnings"),
                       tr("%1 was read, but:\n\n%2")
                           .arg(QFileInfo(path).fileName(), warnings.join(QLatin1Char('\n'))));
}

bool FileController::openFile(const QString &path)
{
    return maybeSave() && openAfterAsking(path);
}

bool FileController::openAfterAsking(const QString &path)
{
    std::unique_ptr<DocumentContent> content;
    if (!readInto(path, tr("Opening %1…").arg(QFileInfo(path).fileName()), &content))
        return false;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const bool project = isProjectFile(path);
    m_state->clearSelection();
    m_document->resetContent(std::move(content), project ? absolute : QString());
    m_suggestedName = project ? QString() : QFileInfo(path).completeBaseName();
    m_recent->add(absolute);
    rememberDirectory(absolute);
    Q_EMIT statusMessage(withNotes(tr("Opened %1").arg(QFileInfo(path).fileName())));
    return true;
}

bool FileController::openRecent(const QString &path)
{
    if (!QFileInfo::exists(path)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Read File"),
                           tr("%1 no longer exists; it was removed from the recent files.")
                               .arg(QDir::toNativeSeparators(path)));
        m_recent->remove(path);
        return false;
    }
    return openFile(path);
}

bool FileController::importMesh(const QString &path)
{
    const QString fileName = QFileInfo(path).fileName();
    std::unique_ptr<DocumentContent> content;
    if (!readInto(path, tr("Importing %1…").arg(fileName), &content))
        return false;
    QString error;
    if (!pushCommand(std::make_unique<ImportMeshCommand>(m_document, std::move(*content), fileName),
                     &error)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Import Mesh"),
                           tr("The mesh in %1 cannot be imported.\n\n%2")
                               .arg(fileName, error.isEmpty() ? tr("It is empty.") : error));
        return false;
    }
    rememberDirectory(path);
    Q_EMIT statusMessage(withNotes(tr("Imported %1").arg(fileName)));
    return true;
}

bool FileController::importReferenceImage(const QString &path, ReferenceView view)
{
    const QString fileName = QFileInfo(path).fileName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Import Image"),
                           tr("Marionette cannot read %1.\n\n%2")
                               .arg(QDir::toNativeSeparators(path), file.errorString()));
        return false;
    }
    ReferenceImage image;
    image.view = view;
    image.name = fileName;
    image.bytes = file.readAll();
    const QImage decoded = image.decode();
    if (decoded.isNull()) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Import Image"),
                           tr("%1 is not an image Marionette can read (PNG, JPEG or BMP).")
                               .arg(QDir::toNativeSeparators(path)));
        return false;
    }
    placeReferenceImage(*m_document, decoded, &image);
    QString error;
    if (!pushCommand(std::make_unique<AddReferenceImageCommand>(m_document, image), &error)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Import Image"),
                           tr("%1 cannot be added as a sketch.\n\n%2").arg(fileName, error));
        return false;
    }
    rememberDirectory(path);
    Q_EMIT statusMessage(tr("Added sketch %1").arg(fileName));
    return true;
}

bool FileController::askReferenceView(const QString &fileName, ReferenceView *view)
{
    const int answer = m_prompts->ask(tr("Reference Image"),
                                      tr("Which view should %1 stand behind?").arg(fileName),
                                      {tr("Front"), tr("Side"), tr("Top")});
    if (answer < 0)
        return false;
    *view = static_cast<ReferenceView>(answer);
    return true;
}

bool FileController::importDroppedFile(const QString &path)
{
    if (isImageFile(path)) {
        ReferenceView view = ReferenceView::Front;
        if (!askReferenceView(QFileInfo(path).fileName(), &view))
            return false;
        return importReferenceImage(path, view);
    }
    if (FormatRegistry::instance().formatForPath(path, FileFormat::Read))
        return importMesh(path);
    m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Import File"),
                       tr("%1 is neither a mesh nor an image Marionette can read.")
                           .arg(QDir::toNativeSeparators(path)));
    return false;
}

bool FileController::save()
{
    const QString path = m_document->filePath();
    if (path.isEmpty() || !isProjectFile(path))
        return saveAsWithDialog();
    return writeProject(path);
}

bool FileController::saveAs(const QString &path)
{
    QString target = path;
    if (QFileInfo(target).suffix().isEmpty())
        target += QStringLiteral(".ms3d");
    if (!isProjectFile(target)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Save Project"),
                           tr("Projects are saved as MilkShape 3D (.ms3d) or glTF (.glb, .gltf) "
                              "files; %1 is neither. Use File ▸ Export to write other formats.")
                               .arg(QFileInfo(target).fileName()));
        return false;
    }
    return writeProject(target);
}

bool FileController::fitsMs3dOrAsks(QString *path)
{
    if (QFileInfo(*path).suffix().compare(QLatin1String("ms3d"), Qt::CaseInsensitive) != 0)
        return true;
    const std::vector<Ms3dFitProblem> problems = ms3dFitProblems(m_document->content());
    if (problems.empty())
        return true;
    QStringList lines;
    bool fixable = true;
    for (const Ms3dFitProblem &problem : problems) {
        lines << QStringLiteral("• ") + problem.description;
        fixable = fixable && problem.fixable;
    }
    const int shown = 12;
    if (lines.size() > shown) {
        const int more = int(lines.size()) - shown;
        lines = lines.mid(0, shown);
        lines << tr("… and %n more.", nullptr, more);
    }
    const QString glbName = QFileInfo(*path).completeBaseName() + QStringLiteral(".glb");
    QString text = tr("%1 cannot hold everything this project has:\n%2\n\n")
                       .arg(QFileInfo(*path).fileName(), lines.join(QLatin1Char('\n')));
    QStringList choices;
    if (fixable) {
        text += tr("Marionette can make it fit (shorten and transliterate the names, round the "
                   "weights: one undo step) and save, or save everything as glTF (%1) instead. "
                   "Cancel to rename things yourself.")
                    .arg(glbName);
        choices << tr("Make It Fit and Save");
    } else {
        text += tr("Only another format can hold it: save it as glTF (%1), which keeps "
                   "everything.")
                    .arg(glbName);
    }
    choices << tr("Save as glTF");
    const int answer = m_prompts->ask(tr("MS3D Cannot Hold This Project"), text, choices);
    if (answer < 0)
        return false;
    const bool saveAsGltf = !fixable || answer == 1;
    if (saveAsGltf) {
        *path = QFileInfo(*path).absolutePath() + QLatin1Char('/') + glbName;
        return true;
    }
    const Ms3dFit fit = planMs3dFit(m_document->content());
    QString error;
    if (!pushCommand(std::make_unique<FitToMs3dCommand>(m_document, fit), &error) &&
        !error.isEmpty()) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Save Project"), error);
        return false;
    }
    m_prompts->message(UserPrompts::Severity::Information, tr("Project Changed to Fit MS3D"),
                       tr("These changes were made (Undo takes them back):\n%1")
                           .arg(fit.report.join(QLatin1Char('\n'))));
    return true;
}

bool FileController::writeProject(const QString &requested)
{
    QString path = requested;
    if (!fitsMs3dOrAsks(&path))
        return false;
    IoError error;
    QStringList warnings;
    if (!FormatRegistry::writeFile(path, m_document->content(), WriteOptions{}, &error,
                                   &warnings)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Save Project"),
                           tr("The project was not saved to %1.\n\n%2")
                               .arg(QDir::toNativeSeparators(path), error.message()));
        return false;
    }
    const QString absolute = QFileInfo(path).absoluteFilePath();
    m_document->setFilePath(absolute);
    m_document->markSaved();
    m_suggestedName.clear();
    m_recent->add(absolute);
    rememberDirectory(absolute);
    if (m_autosave)
        m_autosave->saveNow(); // nothing unsaved any more: drops the recovery file
    if (!warnings.isEmpty())
        m_prompts->message(UserPrompts::Severity::Warning, tr("Saved with Warnings"),
                           warnings.join(QLatin1Char('\n')));
    Q_EMIT statusMessage(tr("Saved %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool FileController::exportAs(const QString &path, const WriteOptions &writeOptions)
{
    IoError error;
    QStringList warnings;
    // Relative texture paths are the project's: look them up beside it.
    WriteOptions options = writeOptions;
    if (options.sourceDirectory.isEmpty() && !m_document->filePath().isEmpty())
        options.sourceDirectory = QFileInfo(m_document->filePath()).absolutePath();
    if (!FormatRegistry::writeFile(path, m_document->content(), options, &error, &warnings)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Export"),
                           tr("Nothing was written to %1.\n\n%2")
                               .arg(QDir::toNativeSeparators(path), error.message()));
        return false;
    }
    rememberDirectory(path);
    if (!warnings.isEmpty())
        m_prompts->message(UserPrompts::Severity::Warning, tr("Exported with Warnings"),
                           warnings.join(QLatin1Char('\n')));
    Q_EMIT statusMessage(tr("Exported %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool FileController::openWithDialog()
{
    if (!maybeSave())
        return false;
    UserPrompts::FileRequest request;
    request.caption = tr("Open Project or Mesh");
    request.directory = lastDirectory();
    request.nameFilters = FormatRegistry::instance().nameFilters(FileFormat::Read);
    const QString path = m_prompts->chooseFile(request);
    // Asked already (before the dialog): "Discard Changes" must not be asked twice.
    return !path.isEmpty() && openAfterAsking(path);
}

bool FileController::importMeshWithDialog()
{
    UserPrompts::FileRequest request;
    request.caption = tr("Import Mesh");
    request.directory = lastDirectory();
    request.nameFilters = FormatRegistry::instance().nameFilters(FileFormat::Read);
    const QString path = m_prompts->chooseFile(request);
    return !path.isEmpty() && importMesh(path);
}

bool FileController::importReferenceWithDialog()
{
    UserPrompts::FileRequest request;
    request.caption = tr("Import Reference Image");
    request.directory = lastDirectory();
    request.nameFilters = {tr("Images (*.png *.jpg *.jpeg *.bmp)"), tr("All files (*)")};
    const QString path = m_prompts->chooseFile(request);
    if (path.isEmpty())
        return false;
    ReferenceView view = ReferenceView::Front;
    return askReferenceView(QFileInfo(path).fileName(), &view) && importReferenceImage(path, view);
}

bool FileController::saveAsWithDialog()
{
    UserPrompts::FileRequest request;
    request.mode = UserPrompts::FileRequest::Mode::Save;
    request.caption = tr("Save Project As");
    QString name = m_document->filePath();
    if (name.isEmpty())
        name = QDir(lastDirectory())
                   .filePath((m_suggestedName.isEmpty() ? tr("untitled") : m_suggestedName) +
                             QStringLiteral(".ms3d"));
    request.directory = name;
    // MS3D first (MilkShape opens it); glTF holds projects of any size and any names.
    for (const char *id : {"ms3d", "glb", "gltf"}) {
        if (const FileFormat *format = FormatRegistry::instance().formatById(QLatin1String(id)))
            request.nameFilters << format->nameFilter();
    }
    const QString path = m_prompts->chooseFile(request);
    return !path.isEmpty() && saveAs(path);
}

bool FileController::exportWithDialog(const QString &formatId, const WriteOptions &options)
{
    const FileFormat *format = FormatRegistry::instance().formatById(formatId);
    if (!format || !format->can(FileFormat::Write)) {
        m_prompts->message(UserPrompts::Severity::Error, tr("Cannot Export"),
                           tr("This build of Marionette cannot write %1 files.").arg(formatId));
        return false;
    }
    UserPrompts::FileRequest request;
    request.mode = UserPrompts::FileRequest::Mode::Save;
    request.caption = tr("Export %1").arg(format->displayName());
    QString base = m_document->filePath().isEmpty()
                       ? (m_suggestedName.isEmpty() ? tr("untitled") : m_suggestedName)
                       : QFileInfo(m_document->filePath()).completeBaseName();
    if (options.posed)
        base += tr("-posed");
    if (formatId == QLatin1String("ms3d") && options.compatible)
        base += tr("-compatible");
    request.directory =
        QDir(lastDirectory()).filePath(base + QLatin1Char('.') + format->extensions().value(0));
    request.nameFilters = {format->nameFilter()};
    QString path = m_prompts->chooseFile(request);
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QLatin1Char('.') + format->extensions().value(0);
    return exportAs(path, options);
}

bool FileController::offerRecovery()
{
    const QList<Autosave::Orphan> orphans =
        Autosave::findOrphans(m_autosave ? m_autosave->directory() : Autosave::defaultDirectory());
    // Every orphan is offered, newest first. The window holds one project: once one is
    // recovered, the others stay on disk and are offered at the next start.
    for (int i = 0; i < orphans.size(); ++i) {
        const Autosave::Orphan &orphan = orphans.at(i);
        const QString name = orphan.originalPath.isEmpty()
                                 ? tr("an untitled project")
                                 : QFileInfo(orphan.originalPath).fileName();
        QString text = tr("Marionette did not close properly. Recover the changes to %1 "
                          "autosaved on %2?")
                           .arg(name, QLocale().toString(orphan.savedAt, QLocale::ShortFormat));
        if (orphans.size() > 1)
            text += QStringLiteral("\n\n") +
                    tr("(Autosaved session %1 of %2.)").arg(i + 1).arg(orphans.size());
        const int answer = m_prompts->ask(tr("Recover Unsaved Work"), text,
                                          {tr("Recover"), tr("Discard"), tr("Keep for Later")});
        if (answer == 1) {
            Autosave::discardOrphan(orphan);
            continue;
        }
        if (answer != 0)
            continue; // keep the file for the next start
        std::unique_ptr<DocumentContent> content;
        if (!readInto(orphan.recoveryFile, tr("Recovering…"), &content)) {
            // A damaged recovery file is kept where it is: it may still be worth something.
            m_prompts->message(UserPrompts::Severity::Warning, tr("Cannot Recover"),
                               tr("The autosaved copy %1 could not be read; it was kept.")
                                   .arg(QDir::toNativeSeparators(orphan.recoveryFile)));
            continue;
        }
        const bool hasOriginal =
            !orphan.originalPath.isEmpty() && isProjectFile(orphan.originalPath);
        m_state->clearSelection();
        m_document->resetContent(std::move(content), hasOriginal ? orphan.originalPath : QString());
        // The recovered work is not saved anywhere yet: mark the document modified.
        m_document->undoStack()->resetClean();
        // The old copy goes only once this session's own copy of the work is on disk.
        QString error;
        if (!m_autosave || m_autosave->saveNow(&error))
            Autosave::discardOrphan(orphan);
        const int kept = int(orphans.size()) - i - 1;
        Q_EMIT statusMessage(
            kept > 0 ? tr("Recovered %1; %n other autosaved sessions are kept for the next start.",
                          nullptr, kept)
                           .arg(name)
                     : tr("Recovered %1").arg(name));
        return true;
    }
    return false;
}

} // namespace marionette
