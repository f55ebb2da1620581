#pragma once

#include "ms3dnames.h"

#include <QValidator>

namespace marionette {

/// The MS3D name rules as a QValidator, for a line edit that renames a group or a material as
/// the user types: characters MS3D cannot store and a 32nd character are not accepted
/// (Invalid), an empty or blank name is Intermediate, anything else Acceptable. fixup() turns
/// pasted text into storableMs3dName(). Its messages: ms3dNameProblem().
class Ms3dNameValidator : public QValidator
{
    Q_OBJECT

public:
    explicit Ms3dNameValidator(Ms3dNameKind kind, QObject *parent = nullptr);

    State validate(QString &input, int &pos) const override;
    void fixup(QString &input) const override;
    /// Why `input` would be refused (translated), empty when it is acceptable.
    QString problem(const QString &input) const { return ms3dNameProblem(input, m_kind); }

private:
    Ms3dNameKind m_kind;
};

} // namespace marionette
