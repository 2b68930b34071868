name: bad
robots: [panda]
