// Names that editors and tools create beside the file being saved and that are never content:
// swap files, backups, lock files, temporaries of atomic saves. The watcher ignores them; the
// real target of "write a temporary, rename it over" is still reported through its rename.
#pragma once

#include <string_view>

namespace tamarin {

// `name` is a file name without folders. Ignored, and nothing else:
//   name~                      backups (vim, emacs, gedit, kate)
//   .#name                     emacs lock files
//   #name#                     emacs auto-save files
//   *.swp *.swo *.swn          vim swap files (the first three names vim tries)
//   *.swx *.swpx               vim's probes for a writable swap folder
//   4913, 5036, ...            vim's probe for a writable folder (4913 + k*123)
//   *.kate-swp                 kate swap files
//   *.tmp, *.tmp-*             temporaries, e.g. Tamarin's own ".frame.png.tmp-<pid>-<n>.png"
//   .goutputstream-*           GLib's g_file_replace (gedit, GNOME apps)
//   *___jb_tmp___ *___jb_old___  JetBrains "safe write"
bool is_editor_noise(std::string_view name);

// Folders never watched: version control metadata (.git .hg .svn), which a checkout rewrites
// wholesale and whose objects would all be hashed.
bool is_skipped_folder(std::string_view name);

}  // namespace tamarin
