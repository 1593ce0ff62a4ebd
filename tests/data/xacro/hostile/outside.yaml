secret: outside-the-tree
