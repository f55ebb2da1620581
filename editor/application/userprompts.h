#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

class QWidget;

namespace marionette {

/// Every message box, question and file dialog the editor shows goes through here, so that GUI
/// tests can answer them without a modal dialog blocking the test (a handler replaces the
/// dialog). Without handlers the real QMessageBox / QFileDialog is shown.
class UserPrompts : public QObject
{
    Q_OBJECT

public:
    enum class Severity { Information, Warning, Error };

    /// A file dialog request: open or save, caption, start folder, name filters.
    struct FileRequest
    {
        enum class Mode { Open, Save } mode = Mode::Open;
        QString caption;
        QString directory;
        QStringList nameFilters;
    };

    using MessageHandler =
        std::function<void(Severity severity, const QString &title, const QString &text)>;
    /// Returns the index of the chosen answer in `choices`, or -1 for "cancel".
    using QuestionHandler =
        std::function<int(const QString &title, const QString &text, const QStringList &choices)>;
    /// Returns the chosen path, or an empty string for "cancel".
    using FileHandler = std::function<QString(const FileRequest &request)>;
    /// Returns the chosen colour, or an invalid QColor for "cancel".
    using ColorHandler = std::function<QColor(const QString &title, const QColor &initial)>;

    explicit UserPrompts(QWidget *dialogParent, QObject *parent = nullptr);

    void setMessageHandler(MessageHandler handler) { m_messageHandler = std::move(handler); }
    void setQuestionHandler(QuestionHandler handler) { m_questionHandler = std::move(handler); }
    void setFileHandler(FileHandler handler) { m_fileHandler = std::move(handler); }
    void setColorHandler(ColorHandler handler) { m_colorHandler = std::move(handler); }

    /// Tells the user something (a dialog, or the test's handler).
    void message(Severity severity, const QString &title, const QString &text);
    /// Asks a question with buttons `choices` (the first is the default); the index chosen or
    /// -1 when the user cancelled (Escape / closing the box).
    int ask(const QString &title, const QString &text, const QStringList &choices);
    /// Asks for a file to open or a path to save to; empty when cancelled.
    QString chooseFile(const FileRequest &request);
    /// Asks for a colour (QColorDialog, alpha included); invalid when cancelled.
    QColor chooseColor(const QString &title, const QColor &initial);

Q_SIGNALS:
    /// Emitted for every message, whether shown by a dialog or a handler (for logs and tests).
    void messageShown(marionette::UserPrompts::Severity severity, const QString &title,
                      const QString &text);

private:
    QWidget *m_dialogParent;
    MessageHandler m_messageHandler;
    QuestionHandler m_questionHandler;
    FileHandler m_fileHandler;
    ColorHandler m_colorHandler;
};

} // namespace marionette
