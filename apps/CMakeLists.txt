# Thin mains: parse the command line and the scene, call the library, write files.
