// English and Spanish: switching the language live (from the Preferences dialog too) and a
// complete Spanish translation of every string the user can meet.
#include "guitesthelpers.h"

#include "editor/application/editorstate.h"
#include "editor/application/languagemanager.h"
#include "editor/application/mainactions.h"
#include "editor/application/mainwindow.h"
#include "editor/application/preferences.h"
#include "editor/files/recentfiles.h"
#include "editor/panels/doflimitseditor.h"
#include "editor/panels/jointinspector.h"
#include "editor/panels/outlinermodel.h"
#include "editor/panels/outlinerpanel.h"
#include "editor/tools/abstracttool.h"
#include "editor/viewport/viewportwidget.h"

#include "model/commands/jointmirror.h"
#include "model/document.h"
#include "model/io/formatregistry.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QPushButton>
#include <QScreen>
#include <QTableWidget>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QUndoView>
#include <QXmlStreamReader>

using namespace marionette;
using namespace marionette::testing;

class TestTranslations : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase()
    {
        isolateUserFolders();
        // Spin boxes parse what is typed in the default locale: make it one with a '.' decimal.
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    }

    void switchingToSpanishTranslatesTheMenus()
    {
        QVERIFY(QFile::exists(QStringLiteral(":/i18n/marionette_es.qm")));
        LanguageManager languages;
        languages.setLanguage(QStringLiteral("en"));
        MainWindow window(&languages);
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(menu(window, "menuFile")->title(), QStringLiteral("&File"));
        Preferences prefs = Preferences::load();
        prefs.language = QStringLiteral("es");
        window.setPreferences(prefs);
        QCOMPARE(languages.currentLanguage(), QStringLiteral("es"));
        QCOMPARE(QCoreApplication::translate("marionette::MainActions", "&File"),
                 QStringLiteral("&Archivo"));
        QCOMPARE(menu(window, "menuFile")->title(), QStringLiteral("&Archivo"));
        QCOMPARE(menu(window, "menuEdit")->title(), QStringLiteral("&Editar"));
        QCOMPARE(menu(window, "menuSkeleton")->title(), QStringLiteral("E&squeleto"));
        QCOMPARE(window.findChild<QDockWidget *>(QStringLiteral("inspectorDock"))->windowTitle(),
                 QStringLiteral("Articulación"));
        QCOMPARE(window.actions()->undo->text(), QStringLiteral("&Deshacer"));
        QCOMPARE(window.windowHandle()->title(), QStringLiteral("Sin título"));
        window.editorState()->selectJoint(jointByHanim(*window.document(), "l_knee"));
        keepScreenshot(window, QStringLiteral("mainwindow-es.png"));
        prefs.language = QStringLiteral("en");
        window.setPreferences(prefs);
        QCOMPARE(menu(window, "menuFile")->title(), QStringLiteral("&File"));
        QCOMPARE(window.windowHandle()->title(), QStringLiteral("Untitled"));
    }

    void preferencesDialogSwitchesLanguageAndAutosave()
    {
        LanguageManager languages;
        languages.setLanguage(QStringLiteral("en"));
        MainWindow window(&languages);
        PromptRecorder windowPrompts(window.prompts());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        bool seen = false;
        answerNextDialog(&window, [&seen](QDialog *dialog) {
            auto *language = dialog->findChild<QComboBox *>(QStringLiteral("languageBox"));
            auto *autosave = dialog->findChild<QSpinBox *>(QStringLiteral("autosaveBox"));
            auto *smooth = dialog->findChild<QComboBox *>(QStringLiteral("antialiasingBox"));
            QVERIFY(language && autosave && smooth);
            QCOMPARE(smooth->currentData().toInt(), int(Antialiasing::Automatic));
            language->setCurrentIndex(language->findData(QStringLiteral("es")));
            autosave->setValue(7);
            smooth->setCurrentIndex(smooth->findData(int(Antialiasing::Off)));
            seen = true;
            dialog->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok)->click();
        });
        window.actions()->preferences->trigger();
        QVERIFY(seen);
        QCOMPARE(menu(window, "menuFile")->title(), QStringLiteral("&Archivo"));
        QCOMPARE(Preferences::load().autosaveMinutes, 7);
        QCOMPARE(Preferences::load().antialiasing, Antialiasing::Off);
        QCOMPARE(Preferences::load().language, QStringLiteral("es"));
        Preferences prefs = Preferences::load();
        prefs.language = QStringLiteral("en");
        prefs.antialiasing = Antialiasing::Automatic;
        window.setPreferences(prefs);
        QCOMPARE(menu(window, "menuFile")->title(), QStringLiteral("&File"));
        QCOMPARE(Preferences::load().antialiasing, Antialiasing::Automatic);
    }

    void fileErrorsFromTheModelAreTranslated()
    {
        // The readers' messages are translated with explicit contexts (OpenMeshFormat,
        // Ms3dReader, ...); a context lupdate does not see would leave them in English.
        LanguageManager languages;
        languages.setLanguage(QStringLiteral("es"));
        const QString empty = m_dir.filePath(QStringLiteral("empty.obj"));
        QFile file(empty);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.close();
        DocumentContent content;
        IoError error;
        QStringList warnings;
        QVERIFY(!FormatRegistry::readFile(empty, &content, &error, &warnings));
        QVERIFY2(error.message().contains(QStringLiteral("vacío")), qPrintable(error.message()));

        const QString notMs3d = m_dir.filePath(QStringLiteral("not.ms3d"));
        QFile bad(notMs3d);
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(QByteArray(64, 'x'));
        bad.close();
        QVERIFY(!FormatRegistry::readFile(notMs3d, &content, &error, &warnings));
        QVERIFY2(error.message().contains(QStringLiteral("MilkShape")) &&
                     !error.message().contains(QStringLiteral("not a MilkShape")),
                 qPrintable(error.message()));
        languages.setLanguage(QStringLiteral("en"));
        QVERIFY(!FormatRegistry::readFile(empty, &content, &error, &warnings));
        QVERIFY2(error.message().contains(QStringLiteral("empty")), qPrintable(error.message()));
    }

    void everyStringHasASpanishTranslation()
    {
        QFile ts(QStringLiteral(MARIONETTE_SOURCE_DIR "/translations/marionette_es.ts"));
        QVERIFY(ts.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&ts);
        int messages = 0;
        QStringList problems;
        QString context, source;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement())
                continue;
            if (xml.name() == QLatin1String("name"))
                context = xml.readElementText();
            else if (xml.name() == QLatin1String("source"))
                source = xml.readElementText();
            else if (xml.name() == QLatin1String("translation")) {
                ++messages;
                const QString type = xml.attributes().value(QLatin1String("type")).toString();
                QString text;
                // Plural forms come as <numerusform> children.
                while (!(xml.isEndElement() && xml.name() == QLatin1String("translation"))) {
                    xml.readNext();
                    if (xml.isCharacters())
                        text += xml.text();
                }
                if (!type.isEmpty())
                    problems << QStringLiteral("%1: '%2' is %3").arg(context, source, type);
                else if (text.trimmed().isEmpty())
                    problems << QStringLiteral("%1: '%2' is empty").arg(context, source);
                // Every placeholder of the source appears in the translation.
                for (int n = 1; n <= 9; ++n) {
                    const QString p = QStringLiteral("%%1").arg(n);
                    if (source.contains(p) && !text.contains(p))
                        problems << QStringLiteral("%1: '%2' lost %3").arg(context, source, p);
                }
            }
        }
        QVERIFY(!xml.hasError());
        QVERIFY(messages > 300);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.mid(0, 20).join('\n')));
    }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
