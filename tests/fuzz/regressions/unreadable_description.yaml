# A robot description that cannot be read (EIO): once an error without a
# location, and a leak inside yaml-cpp; now reported at its path.
name: unreadable_description
robots: [{name: panda, description: /proc/self/mem}]
steps: []
