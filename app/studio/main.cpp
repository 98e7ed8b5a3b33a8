// SPDX-License-Identifier: Apache-2.0
// tamp-studio: the desktop editor and planner.
//   tamp-studio [WORLD] [--screenshot FILE.png [--size WxH]] [--version] [--help]
#include <cstdio>
#include <cstring>
#include <string>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QScreen>
#include <QTimer>

#include "core/paths.h"
#include "core/version.h"
#include "main_window.h"

namespace {

const char* kUsage =
    "Usage: tamp-studio [WORLD] [--screenshot FILE.png [--size WxH]]\n\n"
    "Opens the world editor. With --screenshot, opens WORLD, waits until the window has\n"
    "drawn, saves a screenshot of the whole window to FILE.png and exits (works with\n"
    "QT_QPA_PLATFORM=offscreen).\n\n"
    "Options:\n"
    "  --screenshot FILE   save a PNG of the window and exit\n"
    "  --size WxH          window size for --screenshot (default 1280x800)\n"
    "  --version           print the version\n"
    "  --help              show this help\n\n"
    "Exit codes: 0 success, 1 bad input, 70 internal error.\n";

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

    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("tamp-studio"));
    QApplication::setOrganizationName(QStringLiteral("tamp-studio"));
    QApplication::setApplicationVersion(QString::fromUtf8(ts::core::kVersion));

    QCommandLineParser parser;
    QCommandLineOption screenshot(QStringLiteral("screenshot"), QStringLiteral("save a PNG"),
                                  QStringLiteral("FILE"));
    QCommandLineOption size(QStringLiteral("size"), QStringLiteral("window size"),
                            QStringLiteral("WxH"), QStringLiteral("1280x800"));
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

    ts::widgets::MainWindow window;
    QString world = parser.positionalArguments().value(0);
    if (world.isEmpty()) {
        // The default world, from the installed data or the source tree (core/paths.h).
        world = QString::fromStdString(ts::core::findDataFile("worlds/tabletop.xml"));
    }
    const bool shot = parser.isSet(screenshot);
    if (!world.isEmpty() && !window.openWorld(world) && shot) return 1;

    window.resize(width, height);
    window.show();
    if (!shot) return QApplication::exec();

    const QString out = parser.value(screenshot);
    int rc = 0;
    // Two event-loop turns after show: layout, then paint; then grab the whole window.
    QTimer::singleShot(50, &window, [&] {
        QApplication::processEvents();
        const QPixmap pixmap = window.grab();
        if (pixmap.isNull() || !pixmap.save(out, "PNG")) {
            std::fprintf(stderr, "tamp-studio: cannot write screenshot '%s'\n", qPrintable(out));
            rc = 1;
        }
        QApplication::quit();
    });
    QApplication::exec();
    return rc;
}
