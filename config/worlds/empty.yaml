# No obstacles: free space (the paper's circle and eight).
name: empty
description: "free space"
obstacles: []
