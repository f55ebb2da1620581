#pragma once

#include "model/io/fileformat.h"
#include "model/referenceimage.h"

#include <QObject>
#include <QString>

#include <memory>

class QWidget;

namespace marionette {

class Autosave;
class Document;
class EditorState;
class RecentFiles;
class UserPrompts;
struct DocumentContent;

/// New, open, save, import, export and recovery for the main window. Functions that take a
/// path do the work without any file dialog (tests and the command line call them); the
/// ...WithDialog() variants ask for the path first. Errors go to UserPrompts naming the file
/// and the problem; a failed read or import leaves the document as it was.
class FileController : public QObject
{
    Q_OBJECT

public:
    FileController(Document *document, EditorState *state, UserPrompts *prompts,
                   RecentFiles *recent, Autosave *autosave, QWidget *window);

    /// Asks to save unsaved changes; true when it is fine to discard the document now.
    bool maybeSave();

    bool newDocument();
    /// Opens a project (.ms3d) or a mesh (as an untitled project); asks to save changes first.
    bool openFile(const QString &path);
    /// Replaces the mesh with the one in `path` (one undo step).
    bool importMesh(const QString &path);
    /// Adds the image in `path` as a sketch in `view`, placed on the model (one undo step).
    bool importReferenceImage(const QString &path, ReferenceView view);
    /// A dropped file: images become sketches (the user picks the view), meshes are imported.
    bool importDroppedFile(const QString &path);
    /// Saves to the document's file, or asks for one when it has none (or is not a project).
    bool save();
    /// Saves the project to `path` (".ms3d" is added when there is no suffix).
    bool saveAs(const QString &path);
    /// Writes a copy in the format of `path`'s suffix; the document keeps its file and state.
    bool exportAs(const QString &path, const WriteOptions &options);

    bool openWithDialog();
    bool importMeshWithDialog();
    bool importReferenceWithDialog();
    bool saveAsWithDialog();
    /// `formatId` is "ms3d", "obj" or "ply".
    bool exportWithDialog(const QString &formatId, const WriteOptions &options);
    /// Opens a recent file; one that no longer exists is reported and dropped from the list.
    bool openRecent(const QString &path);

    /// Offers every recovery file crashed sessions left, newest first; true when one was recovered.
    bool offerRecovery();

    /// Folder the file dialogs start in (the last one used).
    QString lastDirectory() const;

Q_SIGNALS:
    /// A short note for the status bar ("Saved body.ms3d").
    void statusMessage(const QString &message);

private:
    /// openFile once the user agreed to what happens to unsaved changes.
    bool openAfterAsking(const QString &path);
    bool readInto(const QString &path, const QString &label, std::unique_ptr<DocumentContent> *out);
    bool writeProject(const QString &path);
    /// Before an MS3D save: when the project has what MS3D cannot hold, asks whether to make it
    /// fit (one undo step) or to save as glTF (`*path` then becomes the .glb). False: cancelled.
    bool fitsMs3dOrAsks(QString *path);
    /// `message` followed by the last read's notes.
    QString withNotes(const QString &message) const;
    /// Lets the user pick the view a sketch goes to; false when cancelled.
    bool askReferenceView(const QString &fileName, ReferenceView *view);
    void rememberDirectory(const QString &path);
    QString documentName() const;
    void showWarnings(const QString &path, const QStringList &warnings);

    Document *m_document;
    EditorState *m_state;
    UserPrompts *m_prompts;
    RecentFiles *m_recent;
    Autosave *m_autosave;
    QWidget *m_window;
    /// Base name for Save As of an untitled document that came from a mesh file.
    QString m_suggestedName;
    /// Notes of the last read (normal import steps), shown with its status message.
    QStringList m_lastNotes;
};

} // namespace marionette
