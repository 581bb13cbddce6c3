//! The enemy of `examples/game_ai.rs` does what the example claims: a
//! retreat that preempts an attack halts it (the `#[on_halted]` hook cancels
//! the swing once, and no strike lands while the enemy retreats), and the
//! enemy patrols while the player is far.

#[path = "../examples/game_ai.rs"]
mod game_ai;

use bt::Status;
use game_ai::{Enemy, Event, FLEE_BELOW, FRAMES, Fight, Note, PATROL, REACH};

fn node(label: &str) -> usize {
    Enemy::NODES
        .iter()
        .find(|n| n.label == label)
        .expect("a node with this label")
        .id
}

fn events_at(log: &[Note], frame: u32, event: Event) -> usize {
    log.iter()
        .filter(|n| n.frame == frame && n.event == event)
        .count()
}

#[test]
fn retreat_halts_the_attack_in_progress() {
    let mut fight = Fight::new();
    let mut enemy = Enemy::new();
    let mut preempted = 0;
    for _ in 0..FRAMES {
        let (winding_up, fleeing) = (fight.windup.is_some(), fight.fleeing);
        fight.step(&mut enemy);
        if fight.fleeing && !fleeing {
            let frame = fight.frame;
            let cancels = events_at(&fight.log, frame, Event::AttackCancelled);
            // Halted once if an attack was in progress, never otherwise.
            assert_eq!(cancels, usize::from(winding_up), "frame {frame}");
            assert_eq!(
                events_at(&fight.log, frame, Event::Strike),
                0,
                "frame {frame}"
            );
            assert_eq!(fight.windup, None, "frame {frame}: the swing was cancelled");
            preempted += cancels;
        }
        if fight.fleeing {
            assert_eq!(
                fight.windup, None,
                "frame {}: no attack while retreating",
                fight.frame
            );
        }
    }
    assert_eq!(preempted, 2, "both fights end with a retreat in mid-swing");

    // Over the whole log: every wind-up ends in exactly one strike or one
    // cancellation, and nothing of an attack happens between a retreat and
    // the end of it.
    let mut swinging = false;
    let mut retreating = false;
    for n in &fight.log {
        match n.event {
            Event::WindUp => {
                assert!(!swinging && !retreating, "{n:?}");
                swinging = true;
            }
            Event::Strike | Event::AttackCancelled => {
                assert!(swinging, "{n:?} without a wind-up");
                assert!(!retreating || n.event == Event::AttackCancelled, "{n:?}");
                swinging = false;
            }
            Event::Flee => retreating = true,
            Event::Healed => retreating = false,
            _ => {}
        }
    }
    let cancels = fight
        .log
        .iter()
        .filter(|n| n.event == Event::AttackCancelled)
        .count();
    assert_eq!(
        cancels, preempted,
        "in this fight only retreats halt attacks"
    );
}

#[test]
fn the_enemy_patrols_while_the_player_is_far() {
    let mut fight = Fight::new();
    let mut enemy = Enemy::new();
    let mut recorder = Enemy::recorder();
    let (patrol, attack) = (node("patrol"), node("attack"));
    let mut far_frames = 0;
    for _ in 0..FRAMES {
        fight.begin_frame();
        let far = fight.distance() > REACH;
        let calm = !fight.wounded();
        enemy.tick_with(&mut fight, &mut recorder);
        if far && calm {
            far_frames += 1;
            let status = recorder.status(patrol);
            assert!(
                matches!(status, Some(Status::Running | Status::Success)),
                "frame {}: patrol {status:?}",
                fight.frame
            );
            assert_eq!(recorder.status(attack), Some(Status::Failure));
            assert_eq!(fight.windup, None);
        }
    }
    assert!(
        far_frames > FRAMES / 2,
        "{far_frames} frames with the player far"
    );

    // Before the player comes near, the enemy walks between the waypoints.
    let early: Vec<_> = fight.log.iter().take_while(|n| n.frame < 100).collect();
    for x in PATROL {
        assert!(
            early.iter().any(|n| n.event == Event::LooksAround(x)),
            "reaches {x}"
        );
    }
    assert!(
        early
            .iter()
            .all(|n| (PATROL[0]..=PATROL[1]).contains(&n.enemy_x))
    );
}

#[test]
fn the_enemy_retreats_only_when_wounded_and_comes_back_healed() {
    let mut fight = Fight::new();
    let mut enemy = Enemy::new();
    for _ in 0..FRAMES {
        fight.step(&mut enemy);
    }
    let flees: Vec<_> = fight
        .log
        .iter()
        .filter(|n| n.event == Event::Flee)
        .collect();
    let heals: Vec<_> = fight
        .log
        .iter()
        .filter(|n| n.event == Event::Healed)
        .collect();
    assert_eq!((flees.len(), heals.len()), (2, 2));
    assert!(flees.iter().all(|n| n.health < FLEE_BELOW));
    assert!(flees.iter().zip(&heals).all(|(f, h)| f.frame < h.frame));
    assert!(!fight.fleeing);
}

#[test]
fn the_fight_is_deterministic() {
    let play = || {
        let mut fight = Fight::new();
        let mut enemy = Enemy::new();
        for _ in 0..FRAMES {
            fight.step(&mut enemy);
        }
        fight.log
    };
    assert_eq!(play(), play());
}
