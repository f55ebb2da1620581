#include "editor/application/userprompts.h"

#include <QColorDialog>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>

namespace marionette {

UserPrompts::UserPrompts(QWidget *dialogParent, QObject *parent)
    : QObject(parent), m_dialogParent(dialogParent)
{}

void UserPrompts::message(Severity severity, const QString &title, const QString &text)
{
    Q_EMIT messageShown(severity, title, text);
    if (m_messageHandler) {
        m_messageHandler(severity, title, text);
        return;
    }
    QMessageBox::Icon icon = QMessageBox::Information;
    if (severity == Severity::Warning)
        icon = QMessageBox::Warning;
    else if (severity == Severity::Error)
        icon = QMessageBox::Critical;
    QMessageBox box(icon, title, text, QMessageBox::Ok, m_dialogParent);
    box.exec();
}

int UserPrompts::ask(const QString &title, const QString &text, const QStringList &choices)
{
    if (m_questionHandler)
        return m_questionHandler(title, text, choices);
    QMessageBox box(QMessageBox::Question, title, text, QMessageBox::NoButton, m_dialogParent);
    QList<QAbstractButton *> buttons;
    for (int i = 0; i < choices.size(); ++i) {
        QPushButton *button = box.addButton(choices.at(i), QMessageBox::ActionRole);
        buttons << button;
        if (i == 0)
            box.setDefaultButton(button);
    }
    QPushButton *cancel = box.addButton(QMessageBox::Cancel);
    box.setEscapeButton(cancel);
    box.exec();
    return static_cast<int>(buttons.indexOf(box.clickedButton()));
}

QString UserPrompts::chooseFile(const FileRequest &request)
{
    if (m_fileHandler)
        return m_fileHandler(request);
    const QString filters = request.nameFilters.join(QStringLiteral(";;"));
    if (request.mode == FileRequest::Mode::Open)
        return QFileDialog::getOpenFileName(m_dialogParent, request.caption, request.directory,
                                            filters);
    return QFileDialog::getSaveFileName(m_dialogParent, request.caption, request.directory,
                                        filters);
}

QColor UserPrompts::chooseColor(const QString &title, const QColor &initial)
{
    if (m_colorHandler)
        return m_colorHandler(title, initial);
    return QColorDialog::getColor(initial, m_dialogParent, title, QColorDialog::ShowAlphaChannel);
}

} // namespace marionette
