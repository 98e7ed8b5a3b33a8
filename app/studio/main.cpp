// SPDX-License-Identifier: Apache-2.0
// tamp-studio: the desktop editor and planner.
//   tamp-studio [WORLD] [--screenshot FILE.png [--size WxH]] [--version] [--help]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTimer>

#include "core/paths.h"
#include "core/version.h"
#include "main_window.h"
#include "planning.h"
#include "planning_panel.h"

namespace {

const char* kUsage =
    "Usage: tamp-studio [WORLD] [--plan [--seed N] [--at T]] [--screenshot FILE.png [--size "
    "WxH]]\n\n"
    "Opens the world editor. With --screenshot, opens WORLD, waits until the window has\n"
    "drawn, saves a screenshot of the whole window to FILE.png and exits (works with\n"
    "QT_QPA_PLATFORM=offscreen).\n\n"
    "Options:\n"
    "  --screenshot FILE   save a PNG of the window and exit\n"
    "  --size WxH          window size for --screenshot (default 1280x800)\n"
    "  --plan              plan the world's stored goals in the background worker; with\n"
    "                      --screenshot, waits for the result and shows the animation\n"
    "  --seed N            planner seed for --plan (default: the world's)\n"
    "  --at T              animation time in seconds for the screenshot (default: the end)\n"
    "  --version           print the version\n"
    "  --help              show this help\n\n"
    "With --screenshot nothing waits for an answer: a world that does not open (bad XML,\n"
    "missing file, a directory) prints the error and exits 1.\n\n"
    "Exit codes: 0 success, 1 bad input, 2 --plan found no plan, 70 internal error.\n";

} // namespace

int main(int argc, char** argv) {
    // Answer --version / --help before QApplication so they work without a display.
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-V") == 0) {
            std::printf("tamp-studio %s\n", ts::core::kVersion);
            return 0;
        }
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::fputs(kUsage, stdout);
            return 0;
        }
    }

    // The renderer needs an OpenGL 3.3 core context; ask for it before any widget exists.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("tamp-studio"));
    QApplication::setOrganizationName(QStringLiteral("tamp-studio"));
    QApplication::setApplicationVersion(QString::fromUtf8(ts::core::kVersion));

    QCommandLineParser parser;
    QCommandLineOption screenshot(QStringLiteral("screenshot"), QStringLiteral("save a PNG"),
                                  QStringLiteral("FILE"));
    QCommandLineOption size(QStringLiteral("size"), QStringLiteral("window size"),
                            QStringLiteral("WxH"), QStringLiteral("1280x800"));
    QCommandLineOption planOpt(QStringLiteral("plan"), QStringLiteral("plan the stored goals"));
    QCommandLineOption seedOpt(QStringLiteral("seed"), QStringLiteral("planner seed"),
                               QStringLiteral("N"));
    QCommandLineOption atOpt(QStringLiteral("at"), QStringLiteral("animation time"),
                             QStringLiteral("T"));
    parser.addOption(planOpt);
    parser.addOption(seedOpt);
    parser.addOption(atOpt);
    parser.addOption(screenshot);
    parser.addOption(size);
    parser.addPositionalArgument(QStringLiteral("world"), QStringLiteral("world file"));
    if (!parser.parse(QApplication::arguments())) {
        std::fprintf(stderr, "tamp-studio: %s\n%s", qPrintable(parser.errorText()), kUsage);
        return 1;
    }
    if (parser.positionalArguments().size() > 1) {
        std::fprintf(stderr, "tamp-studio: at most one world file\n");
        return 1;
    }

    int width = 1280, height = 800;
    if (parser.isSet(size)) {
        const QStringList wh = parser.value(size).split(QLatin1Char('x'));
        bool okW = false, okH = false;
        if (wh.size() == 2) {
            width = wh[0].toInt(&okW);
            height = wh[1].toInt(&okH);
        }
        if (!okW || !okH || width < 64 || height < 64 || width > 8192 || height > 8192) {
            std::fprintf(stderr, "tamp-studio: --size expects WxH between 64 and 8192, got '%s'\n",
                         qPrintable(parser.value(size)));
            return 1;
        }
    }

    const bool shot = parser.isSet(screenshot);
    // Screenshots show the default layout, never the user's saved one.
    ts::widgets::MainWindow window(nullptr, /*restoreSettings=*/!shot);
    if (shot) {
        // Headless: nobody can close a message box. Errors go to stderr; a world that does
        // not open ends the run with exit 1 (below).
        window.setErrorHandler([](const QString& title, const QString& text) {
            std::fprintf(stderr, "tamp-studio: %s: %s\n", qPrintable(title), qPrintable(text));
        });
        window.setQuestionHandler(
            [](const QString&, const QString&, QMessageBox::StandardButtons buttons) {
                return (buttons & QMessageBox::Discard) ? QMessageBox::Discard : QMessageBox::No;
            });
    }
    QString world = parser.positionalArguments().value(0);
    if (world.isEmpty()) {
        // The default world, from the installed data or the source tree (core/paths.h).
        world = QString::fromStdString(ts::core::findDataFile("worlds/tabletop.xml"));
    }
    if (!shot && window.offerRecovery()) world.clear();
    if (!world.isEmpty() && !window.loadWorld(world) && shot) return 1;

    const bool plan = parser.isSet(planOpt);
    bool okSeed = true, okAt = true;
    const qulonglong seed = parser.isSet(seedOpt) ? parser.value(seedOpt).toULongLong(&okSeed) : 0;
    const double at = parser.isSet(atOpt) ? parser.value(atOpt).toDouble(&okAt) : -1.0;
    if (!okSeed || !okAt || (parser.isSet(atOpt) && at < 0)) {
        std::fprintf(stderr,
                     "tamp-studio: --seed expects a non-negative integer and --at seconds >= 0\n");
        return 1;
    }
    if ((parser.isSet(seedOpt) || parser.isSet(atOpt)) && !plan) {
        std::fprintf(stderr, "tamp-studio: --seed and --at need --plan\n");
        return 1;
    }
    if (plan && parser.isSet(seedOpt)) {
        auto settings = window.document()->world().planner;
        settings.seed = seed;
        window.document()->setPlannerSettings(settings);
    }

    window.resize(width, height);
    window.show();
    if (plan) {
        // The planning dock in front and tall enough that the timeline, the solver chart and
        // the animation controls show without scrolling.
        if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("dockPlanning"))) {
            dock->raise();
            QApplication::processEvents();
            window.resizeDocks({dock}, {std::max(360, height * 11 / 20)}, Qt::Vertical);
        }
        QTimer::singleShot(0, &window, [&window] { window.planningPanel()->plan(); });
    }
    if (!shot) return QApplication::exec();

    const QString out = parser.value(screenshot);
    int rc = 0;
    // Two event-loop turns after show: layout, then paint; then grab the whole window.
    auto grab = [&] {
        QApplication::processEvents();
        const QPixmap pixmap = window.grab();
        if (pixmap.isNull() || !pixmap.save(out, "PNG")) {
            std::fprintf(stderr, "tamp-studio: cannot write screenshot '%s'\n", qPrintable(out));
            rc = 1;
        }
        QApplication::quit();
    };
    if (plan) {
        QObject::connect(
            window.planningPanel()->controller(), &ts::widgets::PlanningController::finished,
            &window,
            [&](std::shared_ptr<const ts::tamp::SolveResult> result, const QString& error) {
                if (!result) {
                    std::fprintf(stderr, "tamp-studio: planning could not run: %s\n",
                                 qPrintable(error));
                    rc = 1;
                } else if (result->status != ts::tamp::SolveStatus::Solved) {
                    std::fprintf(stderr, "tamp-studio: %s: %s\n",
                                 ts::tamp::toString(result->status), result->message.c_str());
                    rc = 2;
                }
                auto* panel = window.planningPanel();
                panel->setTime(at >= 0 ? at : panel->replay() ? panel->replay()->duration() : 0.0);
                QTimer::singleShot(100, &window, grab);
            });
    } else {
        QTimer::singleShot(50, &window, grab);
    }
    QApplication::exec();
    return rc;
}
