// keeps each library non-empty while a folder is being filled in; intentionally no code
