#include "ms3dnamevalidator.h"

namespace marionette {

Ms3dNameValidator::Ms3dNameValidator(Ms3dNameKind kind, QObject *parent)
    : QValidator(parent), m_kind(kind)
{}

QValidator::State Ms3dNameValidator::validate(QString &input, int &pos) const
{
    Q_UNUSED(pos);
    if (input.size() > kMaxMs3dNameLength)
        return Invalid;
    for (QChar c : input) {
        if (!isMs3dNameCharacter(c))
            return Invalid;
    }
    return input.trimmed().isEmpty() ? Intermediate : Acceptable;
}

void Ms3dNameValidator::fixup(QString &input) const
{
    input = storableMs3dName(input);
}

} // namespace marionette
