# ui: the document and every edit on it (Qt Gui, no widgets), and the Qt Widgets editor over it.
add_subdirectory(document)
add_subdirectory(widgets)
