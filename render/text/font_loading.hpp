#pragma once
// How long this process has spent reading and parsing font faces (FontSet loads each face on
// its first use), for the stage times of `kinviz figure --stage-times`.

namespace kinviz::render {

/// Milliseconds spent so far in loading font faces (all threads).
double fontLoadingMs();

}  // namespace kinviz::render
