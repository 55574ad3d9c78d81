name: t
scenarios: [fig7a]
controllers: [{name: "", base: dob}]
---
[
