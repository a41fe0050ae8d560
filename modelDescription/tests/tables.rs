//! The initial table, ModelStructure derivation and the built-in unit table.

mod common;

use Causality as C;
use Initial as I;
use Variability as V;
use model_description::*;

/// FMI 2.0.4 §2.2.7, written out cell by cell: (default, allowed) per causality/variability.
fn expected(c: Causality, v: Variability) -> (Option<Initial>, &'static [Initial]) {
    const A: (Option<Initial>, &[Initial]) = (Some(I::Exact), &[I::Exact]);
    const B: (Option<Initial>, &[Initial]) = (Some(I::Calculated), &[I::Approx, I::Calculated]);
    const CC: (Option<Initial>, &[Initial]) =
        (Some(I::Calculated), &[I::Exact, I::Approx, I::Calculated]);
    const NONE: (Option<Initial>, &[Initial]) = (None, &[]);
    match (c, v) {
        (C::Parameter, V::Constant) => NONE,
        (C::Parameter, V::Fixed) => A,
        (C::Parameter, V::Tunable) => A,
        (C::Parameter, V::Discrete) => NONE,
        (C::Parameter, V::Continuous) => NONE,
        (C::CalculatedParameter, V::Constant) => NONE,
        (C::CalculatedParameter, V::Fixed) => B,
        (C::CalculatedParameter, V::Tunable) => B,
        (C::CalculatedParameter, V::Discrete) => NONE,
        (C::CalculatedParameter, V::Continuous) => NONE,
        (C::Input, V::Constant) => NONE,
        (C::Input, V::Fixed) => NONE,
        (C::Input, V::Tunable) => NONE,
        (C::Input, V::Discrete) => NONE,
        (C::Input, V::Continuous) => NONE,
        (C::Output, V::Constant) => A,
        (C::Output, V::Fixed) => NONE,
        (C::Output, V::Tunable) => NONE,
        (C::Output, V::Discrete) => CC,
        (C::Output, V::Continuous) => CC,
        (C::Local, V::Constant) => A,
        (C::Local, V::Fixed) => B,
        (C::Local, V::Tunable) => B,
        (C::Local, V::Discrete) => CC,
        (C::Local, V::Continuous) => CC,
        (C::Independent, V::Constant) => NONE,
        (C::Independent, V::Fixed) => NONE,
        (C::Independent, V::Tunable) => NONE,
        (C::Independent, V::Discrete) => NONE,
        (C::Independent, V::Continuous) => NONE,
    }
}

fn valid(c: Causality, v: Variability) -> bool {
    matches!(
        (c, v),
        (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable)
            | (C::Input, V::Discrete | V::Continuous)
            | (C::Output, V::Constant | V::Discrete | V::Continuous)
            | (C::Local, _)
            | (C::Independent, V::Continuous)
    )
}

#[test]
fn default_and_allowed_initial_for_every_pair() {
    assert_eq!(Causality::ALL.len() * Variability::ALL.len(), 30);
    for &c in Causality::ALL {
        for &v in Variability::ALL {
            let (default, allowed) = expected(c, v);
            assert_eq!(default_initial(c, v), default, "default for {c}/{v}");
            assert_eq!(allowed_initials(c, v), allowed, "allowed for {c}/{v}");
            assert_eq!(
                is_valid_combination(c, v),
                valid(c, v),
                "validity of {c}/{v}"
            );
            if let Some(d) = default {
                assert!(allowed.contains(&d));
            }
        }
    }
}

#[test]
fn enum_spelling_round_trips() {
    for &c in Causality::ALL {
        assert_eq!(c.as_str().parse::<Causality>().unwrap(), c);
    }
    for &v in Variability::ALL {
        assert_eq!(v.to_string().parse::<Variability>().unwrap(), v);
    }
    for &i in Initial::ALL {
        assert_eq!(i.as_str().parse::<Initial>().unwrap(), i);
    }
    assert_eq!(
        Causality::CalculatedParameter.as_str(),
        "calculatedParameter"
    );
    assert!("Parameter".parse::<Causality>().is_err());
}

#[test]
fn model_structure_lists_outputs_and_initial_unknowns() {
    let vars = common::variables();
    let ms = model_structure(&vars);
    let indices = |u: &[Unknown]| u.iter().map(|u| u.index).collect::<Vec<_>>();
    // pos.x (default calculated), vel (exact), count (approx)
    assert_eq!(indices(&ms.outputs), [3, 4, 9]);
    // vel is exact, so it is known at initialization; bias is a calculatedParameter
    assert_eq!(indices(&ms.initial_unknowns), [3, 5, 9]);
    assert!(
        ms.outputs
            .iter()
            .chain(&ms.initial_unknowns)
            .all(|u| u.dependencies.is_none())
    );
    assert_eq!(model_structure(&[]), ModelStructure::default());
}

#[test]
fn unit_definitions_cover_used_units_in_table_order() {
    let vars = common::variables();
    let units = unit_definitions(&vars).unwrap();
    let names: Vec<_> = units.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["m", "m/s", "m/s2", "s", "rad", "rad/s"]);

    let rad_s = &units[5];
    assert_eq!(
        rad_s.base_unit,
        Some(BaseUnit {
            rad: 1,
            s: -1,
            ..BaseUnit::ONE
        })
    );
    let deg_per_rad = 180.0 / std::f64::consts::PI;
    let factor = |u: &Unit, name: &str| {
        u.display_units
            .iter()
            .find(|d| d.name == name)
            .map(|d| (d.factor, d.offset))
    };
    assert_eq!(factor(rad_s, "deg/s"), Some((deg_per_rad, 0.0)));
    assert_eq!(factor(rad_s, "deg/h"), Some((deg_per_rad * 3600.0, 0.0)));
    assert_eq!(factor(&units[4], "deg"), Some((deg_per_rad, 0.0)));
    let (ug, _) = factor(&units[2], "ug").unwrap();
    assert!((ug * 9.80665e-6 - 1.0).abs() < 1e-15);
    assert_eq!(
        units[2].base_unit,
        Some(BaseUnit {
            m: 1,
            s: -2,
            ..BaseUnit::ONE
        })
    );
    let (mg, _) = factor(&units[2], "mg").unwrap();
    assert!((mg * 9.80665e-3 - 1.0).abs() < 1e-15);
    // Noise densities: rad·s^-1/2 and m·s^-3/2 have no integer exponents, so no BaseUnit.
    let arw = builtin_unit("rad/sqrt(s)").unwrap();
    assert_eq!(arw.base_unit, None);
    assert_eq!(factor(&arw, "deg/sqrt(h)"), Some((deg_per_rad * 60.0, 0.0)));
    let vrw = builtin_unit("m/s/sqrt(s)").unwrap();
    assert_eq!(vrw.base_unit, None);
    assert_eq!(factor(&vrw, "m/s/sqrt(h)"), Some((60.0, 0.0)));
    assert_eq!(factor(&builtin_unit("1").unwrap(), "ppm"), Some((1e6, 0.0)));

    let kelvin = builtin_unit("K").unwrap();
    assert_eq!(factor(&kelvin, "degC"), Some((1.0, -273.15)));
    for name in ["1", "1/s", "rad/s2", "kg", "Pa"] {
        assert!(builtin_unit(name).is_some(), "{name}");
    }
    assert!(unit_definitions(&[]).unwrap().is_empty());
}

#[test]
fn unit_definitions_reject_unknown_units_naming_them() {
    let mut vars = common::variables();
    vars.push(common::real(
        "baro.p",
        9,
        C::Output,
        V::Continuous,
        None,
        Some("psi"),
        None,
    ));
    let err = unit_definitions(&vars).unwrap_err();
    assert_eq!(
        err,
        Error::UnknownUnit {
            variable: "baro.p".to_owned(),
            unit: "psi".to_owned()
        }
    );
    assert_eq!(
        err.to_string(),
        "variable \"baro.p\": unit \"psi\" is not in the unit table"
    );

    let mut vars = common::variables();
    if let VariableKind::Real {
        attributes: RealAttributes { display_unit, .. },
        ..
    } = &mut vars[1].kind
    {
        *display_unit = Some("deg".to_owned());
    }
    let message = unit_definitions(&vars).unwrap_err().to_string();
    assert!(
        message.contains("imu.omega[3]")
            && message.contains("\"deg\"")
            && message.contains("rad/s"),
        "{message}"
    );

    let mut vars = common::variables();
    if let VariableKind::Real {
        attributes: RealAttributes {
            unit, display_unit, ..
        },
        ..
    } = &mut vars[2].kind
    {
        *unit = None;
        *display_unit = Some("km".to_owned());
    }
    let message = unit_definitions(&vars).unwrap_err().to_string();
    assert!(
        message.contains("pos.x") && message.contains("without a unit"),
        "{message}"
    );
}
