// ravon_pch compiles the precompiled header; this file only gives the target a source.
