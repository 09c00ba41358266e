name: r5b-digits-garage
batch: "reading-r5b"
style: "digits"
description: >
  On the garage bench there are 3 oil filters, still in their boxes, and a
  couple of rags. 1 socket wrench. 6 bolts in an old tin. A pair of work gloves
  and a 2 litre bottle of coolant at the back.
requests:
  - text: an oil filter
    targets: [filter-1, filter-2, filter-3]
  - text: a bolt
    targets: [bolt-1, bolt-2, bolt-3, bolt-4, bolt-5, bolt-6]
  - text: hand me a rag
    targets: [rag-1, rag-2]
  - text: the coolant
    targets: [bottle-1]
  - text: a glove
    targets: [glove-1, glove-2]
  - text: socket wrench
    targets: [wrench-1]
objects:
  - {id: filter-1, category: oil filter, position: [-0.40, 0.20, 0.06], state: boxed}
  - {id: filter-2, category: oil filter, position: [-0.30, 0.20, 0.06], state: boxed}
  - {id: filter-3, category: oil filter, position: [-0.20, 0.20, 0.06], state: boxed}
  - {id: rag-1, category: rag, position: [0.00, 0.15, 0.01]}
  - {id: rag-2, category: rag, position: [0.10, 0.18, 0.01]}
  - {id: wrench-1, category: socket wrench, position: [0.25, 0.10, 0.02]}
  - {id: tin-1, category: tin, position: [0.40, 0.25, 0.04], age: old}
  - {id: bolt-1, category: bolt, position: [0.39, 0.24, 0.02], in: tin-1}
  - {id: bolt-2, category: bolt, position: [0.41, 0.24, 0.02], in: tin-1}
  - {id: bolt-3, category: bolt, position: [0.40, 0.26, 0.02], in: tin-1}
  - {id: bolt-4, category: bolt, position: [0.39, 0.26, 0.03], in: tin-1}
  - {id: bolt-5, category: bolt, position: [0.41, 0.26, 0.03], in: tin-1}
  - {id: bolt-6, category: bolt, position: [0.40, 0.25, 0.04], in: tin-1}
  - {id: glove-1, category: glove, position: [-0.10, 0.40, 0.01], kind: work}
  - {id: glove-2, category: glove, position: [-0.02, 0.40, 0.01], kind: work}
  - {id: bottle-1, category: bottle, position: [0.20, 0.55, 0.15], contents: coolant, capacity: 2 litre}
