#pragma once
// How far a library that reports no progress of its own (Open CASCADE's STEP and IGES parsers)
// has read a file: while one of these lives, a thread looks every 100 ms at the position of
// this process's descriptor open on the file (Linux: /proc/self/fdinfo) and reports it as the
// fraction of the file's size; once all is read, an estimate of the time the parser takes to
// build on it (it reads nothing then), so the bar keeps moving. Internal to io.
#include <functional>
#include <string>
#include <thread>

namespace io::detail {

class FileReadWatch {
public:
    // `report` is called from the watching thread, with fractions that only grow.
    FileReadWatch(const std::string& path, std::function<void(double)> report);
    ~FileReadWatch(); // stops and joins the thread

    FileReadWatch(const FileReadWatch&) = delete;
    FileReadWatch& operator=(const FileReadWatch&) = delete;

private:
    std::jthread m_thread;
};

} // namespace io::detail
