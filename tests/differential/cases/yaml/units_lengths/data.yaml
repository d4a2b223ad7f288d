m: !meters 2
mm: !millimeters 5
ft: !foot 1
inch: !inches 10
