target_sources(mensura_core PRIVATE)
