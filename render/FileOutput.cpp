#include "FileOutput.h"

#include <QSaveFile>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace render {

std::string writeFileAtomically(const std::string& path, std::string_view data) {
    QSaveFile file(QString::fromStdString(path));
    if (file.open(QIODevice::WriteOnly) &&
        file.write(data.data(), qint64(data.size())) == qint64(data.size()) && file.commit())
        return {};
    return path + ": " + file.errorString().toStdString();
}

std::string lowercaseExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

} // namespace render
