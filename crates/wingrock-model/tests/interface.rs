//! The interface as a downstream model crate uses it: a trait object, and a backend error that
//! keeps its concrete type.

use wingrock_model::{AeroState, AerodynamicModel, Coefficients, ModelError, RecipeOptions, average_derivatives};

#[derive(Debug, thiserror::Error)]
#[error("pivot {0} vanished")]
struct LatticeFailure(usize);

/// A model that fails inside its own computation for any nonzero roll rate.
struct FailsWhenRolling;

impl AerodynamicModel for FailsWhenRolling {
    fn coefficients(&self, s: &AeroState) -> Result<Coefficients, ModelError> {
        if s.pbar != 0.0 {
            return Err(ModelError::backend("test lattice", LatticeFailure(7)));
        }
        Ok(Coefficients::default())
    }
    fn reference_span(&self) -> f64 {
        1.0
    }
    fn reference_area(&self) -> f64 {
        1.0
    }
}

#[test]
fn a_backend_error_passes_through_the_recipe_with_its_type() {
    let model: Box<dyn AerodynamicModel + Send> = Box::new(FailsWhenRolling);
    let e = average_derivatives(&*model, 0.4, 0.1, 0.01, &RecipeOptions::default()).unwrap_err();
    match &e {
        ModelError::Backend { model, source } => {
            assert_eq!(*model, "test lattice");
            assert_eq!(source.downcast_ref::<LatticeFailure>().map(|f| f.0), Some(7));
        }
        other => panic!("expected a backend error, got {other:?}"),
    }
    assert_eq!(e.to_string(), "test lattice: pivot 7 vanished");
    assert_eq!(e.clone(), e);
}
