name: r8a-operator-notes-workshop
batch: "reading-r8a"
style: "operator-notes"
description: >
  Workbench. Near = front edge. Left third: claw hammer, wooden handle, lying diagonal with head
  toward back. Immediately right of it: yellow tape measure. Centre: three screwdrivers in a line
  running front to back: Phillips, flathead, Phillips. Front two have red handles, rear one black.
  Centre back: coffee can containing assorted screws, not counted. Right third: cordless drill on
  its side, spare battery approx. 10 cm to its right. Front right corner: safety glasses lying on a
  folded rag. 10 items total.
requests:
  - text: a Phillips screwdriver
    targets: [screwdriver-1, screwdriver-3]
  - text: the black-handled screwdriver
    targets: [screwdriver-3]
  - text: pass me the rag
    targets: [rag-1]
  - text: the spare battery
    targets: [battery-1]
  - text: the flathead
    targets: [screwdriver-2]
  - text: can I have the wrench
    targets: []
objects:
  - {id: hammer-1, category: hammer, position: [-0.40, 0.35, 0.02], kind: claw, handle: wooden}
  - {id: tape-measure-1, category: tape measure, position: [-0.25, 0.30, 0.03], color: yellow}
  - {id: screwdriver-1, category: screwdriver, position: [0.00, 0.15, 0.015], kind: phillips, color: red}
  - {id: screwdriver-2, category: screwdriver, position: [0.00, 0.25, 0.015], kind: flathead, color: red}
  - {id: screwdriver-3, category: screwdriver, position: [0.00, 0.35, 0.015], kind: phillips, color: black}
  - {id: can-1, category: can, position: [0.00, 0.65, 0.07], kind: coffee, contents: screws}
  - {id: drill-1, category: drill, position: [0.25, 0.45, 0.05], kind: cordless, state: on its side}
  - {id: battery-1, category: battery, position: [0.35, 0.45, 0.03], state: spare}
  - {id: rag-1, category: rag, position: [0.45, 0.12, 0.01], state: folded}
  - {id: safety-glasses-1, category: safety glasses, position: [0.45, 0.12, 0.04], rests_on: rag-1}
