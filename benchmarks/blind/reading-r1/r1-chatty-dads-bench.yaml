name: r1-chatty-dads-bench
batch: reading-r1
style: chatty-prose
description: "This is my dad's old workbench. He built it himself in the garage back in the eighties, and he still comes round on Sundays to \"supervise\", which mostly means drinking tea and telling me I'm holding things wrong. Right now there's his cordless drill near the front on the left, and two clamps, an orange one and a blue one, side by side at the back, the orange one on the left. In between, more or less in the middle, there's a spirit level lying flat and, just in front of it, a block of pine that I was meant to sand last weekend but didn't, because it rained and we went to the pub instead. There's also a tin of wax on the right that he swears by for everything."
requests:
  - text: "a clamp"
    targets: ["clamp-orange", "clamp-blue"]
  - text: "the blue clamp"
    targets: ["clamp-blue"]
  - text: "the wooden block"
    targets: ["block-1"]
  - text: "something to drill a hole with"
    targets: ["drill-1"]
objects:
  - {id: "drill-1", category: "drill", position: [-0.3, 0.25, 0.06], kind: "cordless"}
  - {id: "clamp-orange", category: "clamp", position: [-0.06, 0.65, 0.03], color: "orange"}
  - {id: "clamp-blue", category: "clamp", position: [0.06, 0.65, 0.03], color: "blue"}
  - {id: "level-1", category: "spirit level", position: [-0.02, 0.47, 0.02]}
  - {id: "block-1", category: "block", position: [0.06, 0.36, 0.025], material: "pine"}
  - {id: "tin-1", category: "tin", position: [0.36, 0.4, 0.03], contents: "wax"}
