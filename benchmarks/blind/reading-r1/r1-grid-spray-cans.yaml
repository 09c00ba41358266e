name: r1-grid-spray-cans
batch: reading-r1
style: rows-grids
description: "Six spray cans in a line along the back of the workbench, left to right: white, white, grey, black, blue, blue. In front of the line, two paint brushes, a wide one on the left and a narrow one on the right."
requests:
  - text: "the grey spray can"
    targets: ["spray-3"]
  - text: "a blue spray can"
    targets: ["spray-5", "spray-6"]
  - text: "the black one"
    targets: ["spray-4"]
  - text: "the narrow brush"
    targets: ["brush-narrow"]
objects:
  - {id: "spray-1", category: "spray can", position: [-0.25, 0.65, 0.1], color: "white"}
  - {id: "spray-2", category: "spray can", position: [-0.15, 0.65, 0.1], color: "white"}
  - {id: "spray-3", category: "spray can", position: [-0.05, 0.65, 0.1], color: "grey"}
  - {id: "spray-4", category: "spray can", position: [0.05, 0.65, 0.1], color: "black"}
  - {id: "spray-5", category: "spray can", position: [0.15, 0.65, 0.1], color: "blue"}
  - {id: "spray-6", category: "spray can", position: [0.25, 0.65, 0.1], color: "blue"}
  - {id: "brush-wide", category: "paint brush", position: [-0.1, 0.35, 0.01], width: "wide"}
  - {id: "brush-narrow", category: "paint brush", position: [0.1, 0.35, 0.01], width: "narrow"}
