#pragma once

class QImage;
class QString;

namespace marionette {

struct CommandLineOptions;

/// `marionette --screenshot OUT.png`: opens FILE (or the sample humanoid), renders the chosen
/// view(s) at the requested size, writes the PNG and returns the exit code. Problems go to
/// stderr, naming the file and the reason (exit code 1).
class ScreenshotRenderer
{
public:
    static int run(const CommandLineOptions &options);
};

} // namespace marionette
