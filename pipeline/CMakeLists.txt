# The pipeline library (ltlc::pipeline): filled in below.
