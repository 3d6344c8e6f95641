//! IPOPT options given by name (`optimizer.options`), checked against pounce's own registry of
//! them: the name, the kind of value, its range, and the words a string option takes.
//!
//! pounce would refuse a bad option only when a solve sets it, and the solve would then end as a
//! failed status, far from the file. Checked here, a misspelled name is an error at load, where
//! it is written, with the registered names closest to it; and a number is given to pounce as
//! the kind of option it is (`mu_init: 1` is a real number, `max_iter: 50.0` a whole one).

use std::rc::Rc;

use indexmap::IndexMap;
use pounce_rs::pounce_common::reg_options::{OptionType, RegisteredOption, RegisteredOptions};
use pounce_rs::IpoptApplication;
use serde_json::Value;

/// An option's value as pounce takes it.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum OptionValue {
    Number(f64),
    Integer(i32),
    Text(String),
}

thread_local! {
    /// pounce's registry of options, built once per thread (it is not `Send`).
    static REGISTRY: Rc<RegisteredOptions> =
        Rc::clone(IpoptApplication::new().registered_options());
}

/// `v` as the registered option `tag` takes it, or why it cannot be.
pub(super) fn typed(tag: &str, v: &Value) -> Result<OptionValue, String> {
    REGISTRY.with(|reg| {
        let Some(option) = reg.get_option(tag) else {
            let names: Vec<String> = reg
                .registered_options_in_order()
                .iter()
                .map(|o| o.name.clone())
                .collect();
            let close = crate::error::suggest(tag, names.iter().map(String::as_str));
            return Err(format!(
                "unknown IPOPT option `{tag}`{}",
                crate::error::did_you_mean(&close)
            ));
        };
        value_of(&option, v)
    })
}

fn value_of(option: &RegisteredOption, v: &Value) -> Result<OptionValue, String> {
    let tag = &option.name;
    match option.option_type {
        OptionType::OT_Number => {
            let x = v
                .as_f64()
                .ok_or_else(|| format!("IPOPT option `{tag}` takes a number, found {v}"))?;
            if !option.is_valid_number(x) {
                return Err(format!(
                    "IPOPT option `{tag}` must be {}, found {x}",
                    range(option)
                ));
            }
            Ok(OptionValue::Number(x))
        }
        OptionType::OT_Integer => {
            let k = v
                .as_f64()
                .filter(|x| x.fract() == 0.0 && x.abs() <= i32::MAX as f64)
                .map(|x| x as i32)
                .ok_or_else(|| format!("IPOPT option `{tag}` takes a whole number, found {v}"))?;
            if !option.is_valid_integer(k) {
                return Err(format!(
                    "IPOPT option `{tag}` must be {}, found {k}",
                    range(option)
                ));
            }
            Ok(OptionValue::Integer(k))
        }
        OptionType::OT_String | OptionType::OT_Unknown => {
            let words: Vec<&str> = option
                .valid_strings
                .iter()
                .map(|e| e.value.as_str())
                .collect();
            let text = match v {
                Value::String(s) => s.clone(),
                // YAML's `true`/`false` for IPOPT's yes/no options
                Value::Bool(b) if words.contains(&"yes") && words.contains(&"no") => {
                    if *b { "yes" } else { "no" }.to_string()
                }
                other => {
                    return Err(format!(
                        "IPOPT option `{tag}` takes one of {}, found {other}",
                        listed(&words)
                    ))
                }
            };
            if !option.is_valid_string(&text) {
                let close = crate::error::suggest(&text, words.iter().copied());
                return Err(format!(
                    "IPOPT option `{tag}` takes one of {}, found `{text}`{}",
                    listed(&words),
                    crate::error::did_you_mean(&close)
                ));
            }
            Ok(OptionValue::Text(text))
        }
    }
}

/// The registered range of a number, in words: `> 0`, `between 0 and 1`, `any number`.
fn range(o: &RegisteredOption) -> String {
    let low = |strict: bool| if strict { ">" } else { "≥" };
    let high = |strict: bool| if strict { "<" } else { "≤" };
    match (o.has_lower, o.has_upper) {
        (true, true) => format!(
            "{} {} and {} {}",
            low(o.lower_strict),
            o.lower,
            high(o.upper_strict),
            o.upper
        ),
        (true, false) => format!("{} {}", low(o.lower_strict), o.lower),
        (false, true) => format!("{} {}", high(o.upper_strict), o.upper),
        (false, false) => "a number".into(),
    }
}

fn listed(words: &[&str]) -> String {
    words
        .iter()
        .map(|w| format!("`{w}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Every option of `options` checked; the first bad one's name and the reason.
pub(super) fn check(options: &IndexMap<String, Value>) -> Result<(), (String, String)> {
    for (tag, v) in options {
        typed(tag, v).map_err(|m| (tag.clone(), m))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_value_is_given_as_the_kind_of_option_it_is() {
        assert_eq!(typed("mu_init", &json!(1)), Ok(OptionValue::Number(1.0)));
        assert_eq!(
            typed("max_iter", &json!(50.0)),
            Ok(OptionValue::Integer(50))
        );
        assert_eq!(
            typed("mu_strategy", &json!("adaptive")),
            Ok(OptionValue::Text("adaptive".into()))
        );
        // YAML's booleans for a yes/no option
        assert_eq!(
            typed("warm_start_init_point", &json!(true)),
            Ok(OptionValue::Text("yes".into()))
        );
    }

    #[test]
    fn a_bad_option_says_what_was_expected() {
        let e = typed("mu_intt", &json!(1e-3)).unwrap_err();
        assert!(e.contains("unknown IPOPT option `mu_intt`"), "{e}");
        assert!(e.contains("did you mean") && e.contains("`mu_init`"), "{e}");
        let e = typed("mu_init", &json!("abc")).unwrap_err();
        assert!(e.contains("takes a number"), "{e}");
        let e = typed("max_iter", &json!(-5)).unwrap_err();
        assert!(e.contains("must be ≥ 0"), "{e}");
        let e = typed("max_iter", &json!(2.5)).unwrap_err();
        assert!(e.contains("whole number"), "{e}");
        let e = typed("mu_strategy", &json!("adaptve")).unwrap_err();
        assert!(
            e.contains("`monotone`") && e.contains("did you mean `adaptive`"),
            "{e}"
        );
        let e = typed("bound_push", &json!(0.0)).unwrap_err();
        assert!(e.contains("must be > 0"), "{e}");
    }
}
