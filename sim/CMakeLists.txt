# fingergait::sim — filled in by its owner in this change
