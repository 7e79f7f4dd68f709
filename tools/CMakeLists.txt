# Command-line tools over the libraries.
