# The reload engine and what every command shares (load, plan, open a context, build): a
# library, so the tests and the latency benchmark drive the engine in-process.
tamarin_add_module(live
  SOURCES session.cpp live_workspace.cpp plugin_reloader.cpp dependency_index.cpp
  PUBLIC_LIBS tamarin::render tamarin::platform tamarin::reload)
