# fingergait::contact — filled in by its owner in this change
