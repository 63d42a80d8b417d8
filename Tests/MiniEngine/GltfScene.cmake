# placeholder, replaced by the loader helper
