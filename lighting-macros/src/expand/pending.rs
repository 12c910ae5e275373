//! naga's validation of a model's texts on a thread of its own, while the
//! expansion is written.

use super::*;

/// naga's validation of a model's texts, running on its own thread while
/// the expansion is written ([`Pending::finish`] waits for it): it needs no
/// tokens, only the texts.
pub struct Pending {
    work: Result<std::thread::JoinHandle<Validated>, Validated>,
    /// For each text, the recorded ranges and the fallback its errors go under.
    places: Vec<(Ranges, Sp)>,
}

pub(super) type Validated = Vec<(String, Result<(), valid::Failure>)>;

/// Recorded WGSL byte ranges and the tokens each came from.
pub(super) type Ranges = Vec<(usize, usize, Sp)>;

impl Pending {
    pub(super) fn new(texts: Vec<(String, Ranges, Sp)>) -> Pending {
        let (texts, places): (Vec<String>, Vec<_>) =
            texts.into_iter().map(|(t, s, f)| (t, (s, f))).unzip();
        let job = move || {
            texts
                .into_iter()
                .map(|t| {
                    let r = valid::check(&t).map(drop);
                    (t, r)
                })
                .collect::<Validated>()
        };
        // Without a thread (none could start), the same work, here.
        let work = std::thread::Builder::new()
            .name("naga validation".into())
            .spawn(job.clone())
            .map_err(|_| job());
        Pending { work, places }
    }

    /// Waits for the validation; each text's failure goes to `errors`, under
    /// the Rust tokens that produced the offending WGSL.
    pub fn finish(self, errors: &mut Errors) {
        let results =
            match self.work {
                Ok(handle) => match handle.join() {
                    Ok(r) => r,
                    Err(_) => {
                        errors.push(Sp::call_site().error(
                            "naga panicked while validating the WGSL generated for this model",
                        ));
                        return;
                    }
                },
                Err(r) => r,
            };
        for ((text, r), (spans, fallback)) in results.into_iter().zip(self.places) {
            if let Err(f) = r {
                errors.push(f.report(&text, &spans, fallback));
            }
        }
    }
}
