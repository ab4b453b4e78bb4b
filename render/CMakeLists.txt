# fingergait::render — filled in by its owner in this change
